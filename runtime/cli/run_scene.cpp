#include "runtime/cli/run_scene.hpp"
#include "runtime/core/text.hpp"
#include "runtime/scene/schema.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <utility>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/analysis/polar.hpp"
#include "runtime/cli/series_csv.hpp"
#include "runtime/cli/summary_json.hpp"
#include "runtime/io/atomic_file.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/io/json.hpp"
#include "runtime/io/plot_runner.hpp"
#include "runtime/io/run_directory.hpp"
#include "runtime/scene/validity_json.hpp"

namespace gt {

namespace {

std::string with_suffix(const std::string& base, const std::string& suffix, const std::string& ext) {
  return base + (suffix.empty() ? "" : "_" + suffix) + ext;
}

}  // namespace

RunResult run_scene(const Scene& sc, const std::filesystem::path& out_dir, const RunSettings& settings) {
  const auto t_start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  RunResult res;
  // With a progress line on the terminal (settings.progress is set only then), clear it first.
  const char* clear = settings.progress ? "\r\033[K" : "";
  auto warn = [&](const std::string& w) {
    res.warnings.push_back(w);
    std::cerr << clear << "shearband: warning: " << w << "\n";
  };
  const std::vector<SceneCase> cases = scene_cases(sc);
  // A summary left by an earlier run into this directory would describe other data if this run
  // is interrupted: it goes first (this run's summary is written when its CSV files are).
  RunDirectory dir(out_dir, {"summary.json", "timing.json", "scene.toml"});
  auto write = [&](const std::string& name, const std::string& text) { dir.write(name, text); };
  const SceneOutput& out = sc.output;
  const AnalysisOptions& a = sc.analysis;

  Json runs = Json::arr();
  Json timing_runs = Json::arr();
  Csv minima_csv((sc.sweep ? sc.sweep->parameter : std::string("case")) + ",label,inclination_deg,gamma,crossing");
  const size_t ncase = cases.size();
  for (size_t ci = 0; ci < ncase; ++ci) {
    SceneCase cs = cases[ci];
    cs.params.void_ratio_limit = a.void_ratio_limit;  // also for the polar data of the band state
    const auto t_case = std::chrono::steady_clock::now();
    const std::string tag = cs.label.empty() ? "" : cs.label + ": ";
    const double w_curve = sc.band ? 0.4 : 1.0;
    auto stage = [&](double base, double weight) -> Progress {
      if (!settings.progress) return {};
      return [&, base, weight](double f, const std::string& what) {
        settings.progress((static_cast<double>(ci) + base + weight * std::clamp(f, 0.0, 1.0)) / static_cast<double>(ncase),
                          tag + what);
      };
    };
    Json run = Json::obj();
    run.add("label", Json::str(cs.label)).add("suffix", Json::str(cs.suffix));
    run.add("value", cs.value ? Json::num(*cs.value) : Json::null());
    run.add("parameters", params_json(cs.params, sc));
    Json files = Json::obj();
    Json onset = Json::obj(), band = Json::obj();
    // The first iteration bound reached in this case (runtime/analysis/limits.hpp): the case fails with
    // status "iteration_limit"; results computed before it are still written.
    std::optional<LimitHit> limit;
    bool failed = false;
    auto fail_case = [&](const std::string& msg) {
      failed = true;
      res.errors.push_back(tag + msg);
      std::cerr << clear << "shearband: error: " << tag << msg << "\n";
    };
    auto note_limit = [&](const LimitHit& h) {
      if (!limit) limit = h;
      fail_case(h.message());
    };
    try {
      const Model model(cs.params);
      const BifurcationCurve curve = bifurcation_curve(model, a, stage(0.0, w_curve));
      if (curve.limit_hit) note_limit(*curve.limit_hit);
      const bool has_onset = std::isfinite(curve.minimum.gamma);
      onset.add("shear_strain", Json::num(curve.minimum.gamma))
          .add("inclination_deg", Json::num(curve.minimum.inclination_deg))
          .add("crossing", Json::str(curve.minimum.crossing))
          .add("path_gamma_end", Json::num(curve.path_gamma_end))
          .add("path_end", Json::str(curve.path_end));
      if (has_onset) {
        onset.add("e11", Json::num(curve.onset.e11))
            .add("e22", Json::num(curve.onset.e22))
            .add("nu", Json::num(curve.onset.ev.nu))
            .add("sigma11", Json::num(curve.onset.ev.s[0]))
            .add("sigma22", Json::num(curve.onset.ev.s[3]))
            .add("overlap_over_R", Json::num(largest_overlap(cs.params, curve.onset.q()).over_R));
      } else {
        warn(tag + "no band at any scanned inclination up to gamma = " + format_double(curve.path_gamma_end) +
             " (path end: " + curve.path_end + ")");
      }
      if (cs.value) minima_csv << *cs.value;
      else minima_csv << "";
      minima_csv << cs.label << curve.minimum.inclination_deg << curve.minimum.gamma << curve.minimum.crossing;
      minima_csv.end_row();
      if (out.wants("bifurcation_curve")) {
        const std::string f = with_suffix("bifurcation_curve", cs.suffix, ".csv");
        write(f, curve_csv(curve));
        files.add("bifurcation_curve", Json::str(f));
      }
      if (sc.polar && has_onset) {
        const PolarData pd = polar_data(cs.params, curve.onset.q(), sc.polar_points);
        std::string f;
        if (out.wants("polar_onset")) {
          f = with_suffix("polar_onset", cs.suffix, ".csv");
          write(f, polar_csv(pd));
          files.add("polar_onset", Json::str(f));
        }
        run.add("polar_onset", polar_json(pd, f));
      }
      BandEvolution be;
      bool band_ran = false;
      if (!sc.band) {
        band.add("status", Json::str("not_run"));
      } else if (!has_onset && !a.band_inclination_deg) {
        band.add("status", Json::str("no_onset"));
      } else {
        try {
          be = band_evolution(model, a, curve, stage(w_curve, 1.0 - w_curve));
          band_ran = true;
          if (be.limit_hit) note_limit(*be.limit_hit);
        } catch (const IterationLimit& e) {
          note_limit(e.hit);
          band.add("status", Json::str("iteration_limit")).add("message", Json::str(e.what()));
        } catch (const std::exception& e) {
          fail_case(std::string("band evolution failed: ") + e.what());
          band.add("status", Json::str("error")).add("message", Json::str(e.what()));
        }
      }
      if (band_ran) {
        // The state at the band centre (y = 0; the grid is symmetric about it).
        size_t ic = 0;
        for (size_t i = 1; i < be.y.size(); ++i)
          if (std::abs(be.y[i]) < std::abs(be.y[ic])) ic = i;
        band.add("status", Json::str(be.status)).add("inclination_deg", Json::num(be.inclination_deg));
        if (!be.message.empty()) band.add("message", Json::str(be.message));
        band.add("steps", Json::num(static_cast<double>(be.steps.size())));
        if (!be.steps.empty()) {
          // An arrested band ends with a step of β² ≤ 0 (thickness NaN): report the last finite one.
          double tmin = NAN, tlast = NAN, rmax = NAN, rgamma = NAN;
          for (const auto& s : be.steps) {
            if (std::isfinite(s.moment_residual) && !(s.moment_residual <= rmax)) {
              rmax = s.moment_residual;
              rgamma = s.gamma;
            }
            if (std::isfinite(s.thickness_diameters)) {
              tlast = s.thickness_diameters;
              tmin = std::isfinite(tmin) ? std::min(tmin, tlast) : tlast;
            }
          }
          band.add("initial_shear_strain", Json::num(be.steps.front().gamma))
              .add("final_shear_strain", Json::num(be.steps.back().gamma))
              .add("thickness_diameters_initial", Json::num(be.steps.front().thickness_diameters))
              .add("thickness_diameters_final", Json::num(tlast))
              .add("thickness_diameters_min", Json::num(tmin))
              .add("nu_centre_final", Json::num(be.steps.back().nu_centre))
              // SHEARBAND.md §5, last bullet: relative to max |sigma_yx - sigma_xy| over the band
              .add("moment_residual_max", Json::num(rmax))
              .add("moment_residual_max_at_gamma", Json::num(rgamma))
              .add("moment_residual_final", Json::num(be.steps.back().moment_residual));
        } else {
          band.add("final_shear_strain", Json::null()).add("thickness_diameters_final", Json::null());
        }
        if (!be.omega.empty()) {
          double omax = 0;
          for (double w : be.omega) omax = std::max(omax, std::abs(w));
          band.add("omega_centre_final", Json::num(be.omega[ic])).add("omega_max_abs", Json::num(omax));
        }
        if (out.wants("band_evolution")) {
          const std::string f = with_suffix("band_evolution", cs.suffix, ".csv");
          write(f, band_csv(be));
          files.add("band_evolution", Json::str(f));
        }
        if (out.wants("profile")) {
          const std::string f = with_suffix("profile", cs.suffix, ".csv");
          write(f, profile_csv(be, cs.params.R));
          files.add("profile", Json::str(f));
        }
        if (out.wants("profile_history")) {
          const std::string f = with_suffix("profile_history", cs.suffix, ".csv");
          write(f, profile_history_csv(be, cs.params.R));
          files.add("profile_history", Json::str(f));
        }
        if (sc.polar && ic < be.q.size()) {
          // BandEvolution::q is the accumulated state (onset state plus the band increments).
          const PolarData pd = polar_data(cs.params, be.q[ic], sc.polar_points);
          std::string f;
          if (out.wants("polar_band")) {
            f = with_suffix("polar_band", cs.suffix, ".csv");
            write(f, polar_csv(pd));
            files.add("polar_band", Json::str(f));
          }
          Json pj = polar_json(pd, f);
          pj.add("shear_strain", be.steps.empty() ? Json::null() : Json::num(be.steps.back().gamma));
          run.add("polar_band", pj);
        }
      }
      const ValidityExtremes ve = run_validity(cs.params, band_ran ? be.path : curve.path, be.steps, a.overlap_warning);
      run.add("validity", validity_json(ve));
      if (ve.warned()) warn(overlap_warning_text(ve, tag));
      if (out.wants("homogeneous_path")) {
        // The states the curve marched, up to the band's onset (or the curve's, or the path end).
        const std::string f = with_suffix("homogeneous_path", cs.suffix, ".csv");
        write(f, path_csv(band_ran ? be.path : curve.path, cs.params));
        files.add("homogeneous_path", Json::str(f));
      }
    } catch (const OutputError&) {
      throw;  // a result file cannot be written: stop the run
    } catch (const std::filesystem::filesystem_error&) {
      throw;
    } catch (const IterationLimit& e) {
      note_limit(e.hit);
      run.add("error", Json::str(e.what()));
    } catch (const std::exception& e) {
      fail_case(std::string("analysis failed: ") + e.what());
      run.add("error", Json::str(e.what()));
    }
    // The case status, after label, suffix and value: "ok", "iteration_limit" (with which loop,
    // its bound and where) or "error".
    run.insert(3, "status", Json::str(limit ? "iteration_limit" : failed ? "error" : "ok"));
    if (limit) {
      Json l = Json::obj();
      l.add("loop", Json::str(limit->loop))
          .add("limit", Json::num(static_cast<double>(limit->limit)))
          .add("where", Json::str(limit->where))
          .add("message", Json::str(limit->message()));
      run.insert(4, "iteration_limit", l);
    }
    if (!run.find("validity")) run.add("validity", validity_json(ValidityExtremes(a.overlap_warning)));
    if (!band.find("status")) band.add("status", Json::str("not_run"));
    if (!band.find("final_shear_strain")) band.add("final_shear_strain", Json::null());
    if (!band.find("thickness_diameters_final")) band.add("thickness_diameters_final", Json::null());
    if (!onset.find("shear_strain")) {
      onset.add("shear_strain", Json::null()).add("inclination_deg", Json::null()).add("crossing", Json::str("none"));
    }
    run.add("onset", onset).add("band", band).add("files", files);
    // Wall-clock times go to timing.json only, so that summary.json is deterministic.
    Json tr = Json::obj();
    tr.add("label", Json::str(cs.label)).add("suffix", Json::str(cs.suffix));
    tr.add("timing_s", Json::num(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_case).count()));
    timing_runs.push(tr);
    runs.push(run);
    if (settings.progress) settings.progress(static_cast<double>(ci + 1) / static_cast<double>(ncase), tag + "done");
  }
  if (sc.sweep && out.wants("bifurcation_curve")) write("sweep_minima.csv", minima_csv.text());
  write("scene.toml", to_toml(sc));  // the scene as run, every key resolved (runtime/scene/schema.hpp)

  // The primary run: the one at the scene's own [model] value of the swept key, else the first.
  size_t primary = 0;
  if (sc.sweep) {
    const double bv = sc.model.get(sc.sweep->parameter);
    for (size_t i = 0; i < cases.size(); ++i)
      if (cases[i].value && *cases[i].value == bv) {
        primary = i;
        break;
      }
  }

  Json summary = Json::obj();
  summary.add("scene", Json::str(out.name))
      .add("scene_source", Json::str(sc.source))
      .add("description", Json::str(sc.description))
      .add("program", Json::str("shearband run"))
      .add("parameters", params_json(sc.model, sc))
      .add("options", options_json(sc))
      .add("status", Json::str(res.errors.empty() ? "ok" : "failed"));  // per case: runs[i].status
  if (sc.sweep) {
    Json sw = Json::obj();
    sw.add("parameter", Json::str(sc.sweep->parameter));
    Json vals = Json::arr();
    for (double v : sc.sweep->values) vals.push(Json::num(v));
    sw.add("values", vals);
    Json extra = Json::arr();
    for (const auto& set : sc.sweep->extra) {
      Json e = Json::obj();
      for (const auto& [k, v] : set) e.add(k, Json::num(v));
      extra.push(e);
    }
    sw.add("extra", extra);
    if (out.wants("bifurcation_curve")) sw.add("minima_file", Json::str("sweep_minima.csv"));
    summary.add("sweep", sw);
  } else {
    summary.add("sweep", Json::null());
  }
  summary.add("primary_run", Json::num(static_cast<double>(primary)));
  summary.add("onset", *runs.elements()[primary].find("onset")).add("band", *runs.elements()[primary].find("band"))
      .add("validity", *runs.elements()[primary].find("validity"));
  summary.add("runs", runs);
  Json errs = Json::arr();
  for (const auto& e : res.errors) errs.push(Json::str(e));
  summary.add("errors", errs);

  const bool want_plots = settings.plots && out.plots;
  auto finish_summary = [&](const PlotOutcome& po) {
    const bool pending = po.status == "pending";
    if (!pending && po.status != "disabled" && !po.message.empty()) warn(po.message);  // in this summary's warnings
    Json s = summary;
    s.add("plots", plots_json(po.status, po.message, po.files));
    Json warns = Json::arr();
    for (const auto& w : res.warnings) warns.push(Json::str(w));
    s.add("warnings", warns);
    std::vector<std::string> all = dir.files();
    for (const auto& f : po.files) all.push_back(f);
    all.push_back("summary.json");
    Json fl = Json::arr();
    for (const auto& f : all) fl.push(Json::str(f));
    s.add("files", fl);
    write_file_atomic(out_dir / "summary.json", s.text());
    if (pending && settings.progress) settings.progress(1.0, "plots");
  };
  // timing.json: the wall-clock times (the one output that differs between two runs), written
  // just before the final summary.json.
  auto write_timing = [&] {
    Json t = Json::obj();
    t.add("scene", Json::str(out.name))
        .add("note", Json::str("wall-clock seconds: the whole run including plots, and each case's analysis and output"))
        .add("timing_s", Json::num(elapsed()))
        .add("runs", timing_runs);
    write("timing.json", t.text());
  };

  const PlotOutcome po = plot_and_finish(
      out_dir / "summary.json", want_plots, settings.plots ? "[output] plots = false" : "--no-plots",
      {find_python(settings.python), find_plot_script(settings.plot_script), find_plot_timeout(settings.plot_timeout_s), {}},
      finish_summary, write_timing);
  res.plots_status = po.status;
  res.files = dir.files();
  res.files.insert(res.files.end(), po.files.begin(), po.files.end());
  res.files.push_back("summary.json");
  res.seconds = elapsed();
  return res;
}

}  // namespace gt
