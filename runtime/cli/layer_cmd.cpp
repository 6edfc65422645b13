// `shearband layer` (layer_cmd.hpp): scene → run_layer (runtime/layer) → files.
#include "runtime/cli/layer_cmd.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "layer_scene.hpp"
#include "runtime/cli/summary_json.hpp"
#include "runtime/io/atomic_file.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/io/interrupts.hpp"
#include "runtime/io/json.hpp"
#include "runtime/io/plot_runner.hpp"
#include "runtime/io/run_directory.hpp"
#include "runtime/layer/layer_fields.hpp"
#include "runtime/layer/layer_run.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/scene/schema.hpp"
#include "runtime/scene/validity_json.hpp"

namespace gt::cli {

namespace {

using namespace gt::layer;

std::string layer_footer() {
  std::string o =
      "Scene format (TOML; the documented example is scenes/layer.toml, also printed by --print-default):\n"
      "[model] and [analysis] as for `shearband run` (see `shearband run --help`; [analysis] spin gives\n"
      "theta_B at the minimum of its bifurcation curve unless band_inclination_deg is set), and\n"
      "  [layer]\n";
  for (const auto& f : layer_fields()) {
    std::string head = "    " + f.name + " = " + field_text(f.get(LayerSpec{}));
    if (!f.default_note.empty()) head = "    " + f.name + " (" + f.default_note + ")";
    o += head + "\n        " + f.doc + "; " + f.range(LayerSpec{}) + "\n";
  }
  o += "  [output]  name (default: the scene file's name), plots (true)\n"
       "Every key left out takes its default; unknown keys and bad values are refused (exit 2) with the\n"
       "line, the key, the value and the allowed range; nothing is written then.\n"
       "\n"
       "Output directory (each file written to <name>.tmp and renamed; summary.json last):\n"
       "  scene.toml            the scene as run, every key stated\n"
       "  layer_steps.csv       per step: gamma (centre), U, V (tangential, normal jump), V2 (global vertical\n"
       "                        jump U sin(theta_B) + V cos(theta_B)) [m], Tx, Ty [N/m],\n"
       "                        newton, cuts, residual, thickness_rate_diameters (half-peak width of the\n"
       "                        step's shear increment), thickness_omega_diameters (width of omega >= 10 %\n"
       "                        of its peak), pi_over_beta_diameters (SHEARBAND.md section 4 at the layer's\n"
       "                        centre state, same reading), beta2, rate_ratio, nu_centre, snap_back,\n"
       "                        band_m0_thickness_diameters, band_m0_moment_residual (section 5 at that gamma),\n"
       "                        the validity columns of `shearband run --help`, the worst over the layer\n"
       "  layer_profiles.csv    profile,gamma,y,y_diameters,omega,e11,e12,e21,e22,k1,k2,nu,contact_fraction\n"
       "                        (quadrature points; profiles at [layer] profiles centre strains)\n"
       "  layer_nodes.csv       profile,gamma,y,y_diameters,ux,uy,omega (nodes)\n"
       "  band_m0.csv           gamma,thickness_diameters of the section 5 procedure (compare_band_m0)\n"
       "  summary.json          scene, parameters, options, layer, status, onset, band, validity (the\n"
       "                        extremes of the validity columns; a warning past [analysis] overlap_warning),\n"
       "                        moment_balance\n"
       "                        (the layer's moment rows beside the section 5 procedure's), newton, files\n"
       "  timing.json           wall-clock seconds\n"
       "  layer_*.png           thickness against gamma, omega and nu profiles (runtime/plot/plot.py)\n"
       "Two runs give byte-identical CSV and summary.json. A progress line goes to stderr on a terminal.\n"
       "Interrupts (SIGINT, SIGTERM, SIGHUP): the temporary file is removed, exit 130, 143, 129.\n"
       "Exit status: 0 done, 2 bad scene or unwritable output, 3 the layer stopped before gamma_stop\n"
       "(status step_failed or iteration_limit in summary.json; what was computed is written), 4 the\n"
       "plot script failed.\n";
  return o;
}

Json layer_options_json(const Scene& sc) {
  Json o = Json::obj();
  for (const auto& f : scene_layer_fields()) {
    const FieldValue v = f.get(sc);
    if (const double* d = std::get_if<double>(&v)) o.add(f.name, Json::num(*d));
    else if (const auto* i = std::get_if<std::int64_t>(&v)) o.add(f.name, Json::integer(*i));
    else if (const bool* b = std::get_if<bool>(&v)) o.add(f.name, Json::boolean(*b));
    else if (const auto* s = std::get_if<std::string>(&v)) o.add(f.name, Json::str(*s));
    else o.add(f.name, Json::null());
  }
  return o;
}

}  // namespace

std::string_view default_layer_scene_text() { return kDefaultLayerScene; }

CLI::App* add_layer_subcommand(CLI::App& app, LayerArgs& args) {
  auto* c = app.add_subcommand("layer",
                               "Solve the shear band as a nonlinear Cosserat layer (LAYER.md): thickness, rotation "
                               "and void-ratio profiles beside the section 5 procedure; CSV, summary.json, PNGs");
  c->add_option("scene", args.scene, "scene file (TOML); default: the embedded scenes/layer.toml");
  c->add_option("--out", args.out, "output directory (created if needed); default: out/<[output] name>");
  c->add_flag("--no-plots", args.no_plots, "do not make PNG plots");
  c->add_flag("--check", args.check, "parse and validate the scene, write nothing");
  c->add_flag("--print-default", args.print_default, "print the embedded default layer scene and exit");
  c->footer(layer_footer());
  return c;
}

int layer_command(const LayerArgs& args) {
  if (args.print_default) {
    std::cout << default_layer_scene_text();
    return 0;
  }
  const auto t_start = std::chrono::steady_clock::now();
  Scene sc;
  try {
    sc = args.scene.empty() ? parse_scene(default_layer_scene_text(), "<embedded default layer scene>", SceneKind::layer)
                            : load_scene(args.scene, SceneKind::layer);  // validates [model]
  } catch (const std::exception& e) {
    std::cerr << "shearband layer: error: " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("out") / sc.output.name : std::filesystem::path(args.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out)) {
    std::cerr << "shearband layer: error: output directory '" << out.string()
              << "' exists and is not a directory; --out must name a directory that can be created and written\n";
    return 2;
  }
  if (args.check) {
    std::cout << "layer scene " << sc.output.name << " (" << sc.source << "): valid, output directory " << out.string()
              << "\n";
    return 0;
  }
  install_interrupt_cleanup();
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  auto last = std::chrono::steady_clock::now();
  MarchOptions mo;
  mo.progress = [&](double f, const std::string& what) {
    if (!tty) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(100) && f < 1.0) return;
    last = now;
    std::fprintf(stderr, "\r\033[Kshearband layer: [%3d%%] %.60s", static_cast<int>(100 * f + 0.5), what.c_str());
    std::fflush(stderr);
  };
  LayerRun r;
  try {
    RunDirectory dir(out);
    r = run_layer(sc.model, sc.analysis, sc.layer, mo);
    if (tty) std::fprintf(stderr, "\r\033[K");
    auto write = [&](const std::string& name, const std::string& text) { dir.write(name, text); };
    const auto& m = r.march;
    const double D = r.diameter;
    Csv steps("gamma,U,V,V2,Tx,Ty,newton,cuts,residual,thickness_rate_diameters,thickness_omega_diameters,"
              "pi_over_beta_diameters,beta2,rate_ratio,nu_centre,snap_back,band_m0_thickness_diameters,"
              "band_m0_moment_residual,overlap_over_R,coordination_number,contact_fraction,sliding_fraction,"
              "nu_to_min,nu_to_max");
    ValidityExtremes ve(sc.analysis.overlap_warning);
    for (const auto& s : m.steps) {
      ve.add(s.validity, s.gamma);
      steps << s.gamma << s.U << s.V << s.V2 << s.Tx << s.Ty << double(s.newton) << double(s.cuts) << s.residual
            << s.thickness_rate << s.thickness_omega << s.pi_over_beta << s.beta2 << s.rate_ratio << s.nu_centre
            << double(s.snap_back ? 1 : 0) << (r.band ? band_thickness_at(*r.band, s.gamma) : NAN)
            << (r.band ? band_moment_residual_at(*r.band, s.gamma) : NAN);
      const Validity& v = s.validity;
      steps << v.overlap_over_R << v.coordination_number << v.contact_fraction << v.sliding_fraction << v.nu_to_min
            << v.nu_to_max;
      steps.end_row();
    }
    write("layer_steps.csv", steps.text());
    Csv prof("profile,gamma,y,y_diameters,omega,e11,e12,e21,e22,k1,k2,nu,contact_fraction");
    Csv nodes("profile,gamma,y,y_diameters,ux,uy,omega");
    for (size_t k = 0; k < m.profiles.size(); ++k) {
      const auto& p = m.profiles[k];
      for (size_t i = 0; i < p.y_qp.size(); ++i) {
        prof << double(k) << p.gamma << p.y_qp[i] << p.y_qp[i] / D << p.omega_qp[i];
        for (double v : p.q[i]) prof << v;
        prof << p.nu[i] << p.contact_fraction[i];
        prof.end_row();
      }
      for (size_t i = 0; i < p.y_node.size(); ++i) {
        nodes << double(k) << p.gamma << p.y_node[i] << p.y_node[i] / D << p.ux[i] << p.uy[i] << p.omega[i];
        nodes.end_row();
      }
    }
    write("layer_profiles.csv", prof.text());
    write("layer_nodes.csv", nodes.text());
    if (r.band) {
      Csv b("gamma,thickness_diameters");
      for (const auto& s : r.band->steps) {
        b << s.gamma << s.thickness_diameters;
        b.end_row();
      }
      write("band_m0.csv", b.text());
    }
    write("scene.toml", to_toml(sc));
    // summary.json (deterministic: no times).
    Json s = Json::obj();
    s.add("scene", Json::str(sc.output.name)).add("source", Json::str(sc.source));
    s.add("description", Json::str(sc.description));
    s.add("parameters", params_json(sc.model, sc));
    s.add("options", options_json(sc));
    Json lo = layer_options_json(sc);
    s.add("layer_options", lo);
    const bool ok = m.status == "reached_gamma_stop";
    s.add("status", Json::str(ok ? "ok" : m.status));
    if (!m.message.empty()) s.add("message", Json::str(m.message));
    Json setup = Json::obj();
    setup.add("spin", Json::str(spin_reading_name(r.spin)))
        .add("inclination_deg", Json::num(r.theta_B_deg))
        .add("inclination_source", Json::str(r.theta_source))
        .add("analysis_onset_gamma", Json::num(r.analysis_onset_gamma))
        .add("start_gamma", Json::num(r.start_gamma))
        .add("H_m", Json::num(r.H))
        .add("elements", Json::integer(r.elements))
        .add("element_order", Json::integer(2))
        .add("h_min_diameters", Json::num(r.h_min / D))
        .add("imperfection", Json::str("nu0 raised by the relative amplitude in the central element(s)"));
    s.add("layer", setup);
    Json onset = Json::obj();
    onset.add("gamma", Json::num(m.onset_gamma))
        .add("criterion", Json::str("first step whose shear-increment half-peak width is below H/2"))
        .add("snap_back_gamma", Json::num(m.snap_back_gamma));
    s.add("onset", onset);
    Json band = Json::obj();
    const StepRecord* fin = m.steps.empty() ? nullptr : &m.steps.back();
    band.add("gamma_final", Json::num(fin ? fin->gamma : NAN));
    Json th = Json::obj();
    th.add("half_peak", Json::num(fin ? fin->thickness_rate : NAN)).add("omega", Json::num(fin ? fin->thickness_omega : NAN));
    band.add("thickness_diameters_final", th);
    band.add("pi_over_beta_centre_diameters_final", Json::num(fin ? fin->pi_over_beta : NAN));
    band.add("band_m0_thickness_diameters_final", Json::num(r.band && fin ? band_thickness_at(*r.band, fin->gamma) : NAN));
    if (!r.band_error.empty()) band.add("band_m0_error", Json::str(r.band_error));
    s.add("band", band);
    s.add("validity", validity_json(ve));  // the worst over the layer's quadrature points, by step
    if (ve.warned()) std::cerr << "shearband layer: warning: " << overlap_warning_text(ve, "") << "\n";
    // Moment balance (LAYER.md §5 last bullet): the layer's own residual beside the §5 procedure's
    // (runtime/analysis/moment_residual.hpp) for the same reading at the same centre γ.
    Json mb = Json::obj();
    mb.add("layer_moment_rows_final", Json::num(fin ? fin->moment_residual : NAN))
        .add("layer_moment_rows_relative_final", Json::num(fin ? fin->moment_residual_relative : NAN))
        .add("band_m0_moment_residual_final", Json::num(r.band && fin ? band_moment_residual_at(*r.band, fin->gamma) : NAN))
        .add("band_m0_moment_residual_max", Json::num(r.band ? band_moment_residual_max(*r.band) : NAN))
        .add("definitions",
             Json::str("layer_moment_rows: largest omega row of the discrete residual over the traction scale; "
                       "_relative: each row over its own integral of |sigma_xy - sigma_yx| |N_i|; band_m0: max over "
                       "the band of |mu_y' + sigma_yx - sigma_xy| / max |sigma_yx - sigma_xy| of the section 5 "
                       "procedure at the layer's final centre gamma (interpolated) and over its evolution"));
    s.add("moment_balance", mb);
    Json nw = Json::obj();
    const double nsteps = std::max<double>(1.0, double(m.steps.size()) - 1);
    nw.add("steps", Json::integer(long(m.steps.size()) - 1))
        .add("iterations_total", Json::integer(m.newton_total))
        .add("iterations_per_step", Json::num(double(m.newton_total) / nsteps))
        .add("iterations_max", Json::integer(m.newton_max))
        .add("cuts_total", Json::integer(m.cuts_total))
        .add("residual_final", Json::num(m.final_residual))
        .add("moment_rows_residual_final", Json::num(fin ? fin->moment_residual : NAN))
        .add("tolerance", Json::num(1e-10));
    s.add("newton", nw);
    const bool want_plots = !args.no_plots && sc.output.plots;
    auto finish = [&](const PlotOutcome& po) {
      Json t = s;
      t.add("plots", plots_json(po.status, po.message, po.files));
      Json fl = Json::arr();
      for (const auto& f : dir.files()) fl.push(Json::str(f));
      for (const auto& f : po.files) fl.push(Json::str(f));
      fl.push(Json::str("summary.json"));
      t.add("files", fl);
      write_file_atomic(out / "summary.json", t.text());
    };
    auto timing = [&] {
      Json t = Json::obj();
      t.add("timing_s", Json::num(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count()))
          .add("march_s", Json::num(r.seconds_march));
      write_file_atomic(out / "timing.json", t.text());
    };
    const PlotOutcome po = plot_and_finish(out / "summary.json", want_plots,
                                           args.no_plots ? "--no-plots" : "[output] plots = false",
                                           {find_python(""), find_plot_script(""), find_plot_timeout(0), {}}, finish, timing);
    if (po.status != "disabled" && !po.message.empty()) std::cerr << "shearband layer: warning: " << po.message << "\n";
    std::printf("shearband layer: %s reading, theta_B = %.3f deg: %s at gamma = %.4f after %zu steps (%.2f s); "
                "thickness %.3f (half peak) / %.3f (omega) diameters; wrote %s\n",
                spin_reading_name(r.spin), r.theta_B_deg, ok ? "done" : m.status.c_str(), fin ? fin->gamma : NAN,
                m.steps.size() ? m.steps.size() - 1 : 0, r.seconds_march, fin ? fin->thickness_rate : NAN,
                fin ? fin->thickness_omega : NAN, out.string().c_str());
    if (!ok) {
      std::cerr << "shearband layer: stopped before gamma_stop: " << m.status << ": " << m.message << "\n";
      return 3;
    }
    if (po.status == "failed") return 4;
  } catch (const std::exception& e) {
    if (tty) std::fprintf(stderr, "\r\033[K");
    std::cerr << "shearband layer: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace gt::cli
