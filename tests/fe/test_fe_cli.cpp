// shearband-fe as a program: --help, --print-default (the embedded scene is scenes/fe_default.toml
// byte for byte), bad scenes refused with the key, the value and the range (exit 2, no output),
// the resolved scene.toml, and fe_to_toml read back to the same scene.
#include <unistd.h>

#include <catch2/catch.hpp>

#include "runtime/fe/fe_scene.hpp"
#include "tests/fe/spawn.hpp"

using namespace gt::fe;
using namespace gt::fe::test;

TEST_CASE("FE scene defaults, round trip and the embedded default", "[cli]") {
  CHECK(std::string(fe_default_scene_text()) == read_text(std::string(GT_SOURCE_DIR) + "/scenes/fe_default.toml"));
  const FeScene d = fe_default_scene();
  const FeScene empty = parse_fe_scene("[specimen]\n", "empty");  // every key at its default
  CHECK(fe_to_toml(empty).find("W = 10.0") != std::string::npos);
  const FeScene back = parse_fe_scene(fe_to_toml(d), "round trip");
  CHECK(fe_to_toml(back) == fe_to_toml(d));
  CHECK(back.specimen.h == d.specimen.h);
  CHECK(back.base.model.nu0 == d.base.model.nu0);
}

TEST_CASE("FE scene errors name the key, the value and the range", "[cli]") {
  auto message = [](const std::string& text) {
    try {
      (void)parse_fe_scene(text, "bad.toml");
    } catch (const gt::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string unknown = message("[specimen]\nwidth = 3.0\n");
  CHECK(unknown.find("width") != std::string::npos);
  CHECK(unknown.find("allowed") != std::string::npos);
  const std::string range = message("[specimen]\nh = -1.0\n");
  CHECK(range.find("h = -1") != std::string::npos);
  CHECK(range.find("(0, ") != std::string::npos);
  CHECK(range.find("bad.toml, line 2") != std::string::npos);
  const std::string choice = message("[loading]\nsolver = \"cg\"\n");
  CHECK(choice.find("\"mumps\", \"gmres_amg\"") != std::string::npos);
  const std::string control = message("[loading]\ncontrol = \"arc\"\n");
  CHECK(control.find("control = \"arc\"") != std::string::npos);  // the `run` parser quotes a string
  CHECK(control.find("\"displacement\", \"auto\", \"arc_length\"") != std::string::npos);
  CHECK(message("[loading]\narc_steps_max = 0\n").find("arc_steps_max = 0") != std::string::npos);
  const std::string model = message("[model]\nnu0 = 0.9\n");  // the `run` parser's message
  CHECK(model.find("nu0") != std::string::npos);
  CHECK(model.find("bad.toml, line 2") != std::string::npos);
  CHECK(message("[loads]\nx = 1\n").find("loads") != std::string::npos);
  CHECK(message("[specimen]\nu_degree = 1.5\n").find("integer") != std::string::npos);
  // [output] overlap_warning, in R: [0, 2] (0 = off), as [analysis] overlap_warning of `run`
  for (const char* v : {"-0.1", "2.5", "nan"}) {
    const std::string m = message(std::string("[output]\noverlap_warning = ") + v + "\n");
    INFO(m);
    CHECK(m.find("overlap_warning = ") != std::string::npos);
    CHECK(m.find("[0, 2]") != std::string::npos);
    CHECK(m.find("bad.toml, line 2") != std::string::npos);
  }
  CHECK(message("[output]\noverlap_warning = 0.0\n") == "accepted");
  // [output] eigenvalues: [0, 50] (0 = off); [specimen] imperfection = "eigenmode" accepted
  CHECK(message("[output]\neigenvalues = 50\n") == "accepted");
  const std::string eig = message("[output]\neigenvalues = 51\n");
  CHECK(eig.find("eigenvalues = 51") != std::string::npos);
  CHECK(eig.find("[0, 50]") != std::string::npos);
  CHECK(message("[specimen]\nimperfection = \"eigenmode\"\n") == "accepted");
  CHECK(message("[output]\noverlap_warning = 2.0\n") == "accepted");
}

TEST_CASE("shearband-fe --help, --print-default, bad input and scene.toml", "[cli]") {
  const auto dir = fresh_dir("cli");
  const std::string exe = std::string("\"") + GT_SHEARBAND_FE_EXE + "\"";
  const Ran help = run_command(exe + " --help", dir / "help.log");
  CHECK(help.code == 0);
  CHECK(help.out.find("--out") != std::string::npos);
  const Ran pd = run_command(exe + " --print-default", dir / "pd.log");
  CHECK(pd.code == 0);
  CHECK(pd.out == std::string(fe_default_scene_text()));
  {
    std::ofstream f(dir / "bad.toml");
    f << "[specimen]\nW = 4.0\nweak_x = 5.0\n";
  }
  const Ran bad = run_command(exe + " \"" + (dir / "bad.toml").string() + "\" --out \"" + (dir / "bad").string() + "\"",
                              dir / "bad.log");
  CHECK(bad.code == 2);
  CHECK(bad.out.find("weak_x = 5") != std::string::npos);
  CHECK(bad.out.find("[0, W] = [0, 4]") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "bad"));
  {
    std::ofstream f(dir / "tiny.toml");
    f << "[specimen]\nW = 2.0\nH = 4.0\nh = 1.0\nweak_y = 2.0\nimperfection = \"none\"\n[loading]\nstrain_max = 0.002\n"
         "strain_step = 0.001\n[output]\nplots = false\n";
  }
  const Ran ok = run_command(exe + " \"" + (dir / "tiny.toml").string() + "\" --out \"" + (dir / "tiny").string() + "\"",
                             dir / "tiny.log");
  INFO(ok.out);
  CHECK(ok.code == 0);
  CHECK(ok.out.find("step 2:") != std::string::npos);  // a progress line per load step
  const FeScene resolved = load_fe_scene((dir / "tiny" / "scene.toml").string());
  CHECK(resolved.specimen.W == 2.0);
  CHECK(resolved.loading.strain_step == 0.001);
  CHECK(std::filesystem::exists(dir / "tiny" / "summary.json"));
  CHECK(std::filesystem::exists(dir / "tiny" / "load_displacement.csv"));
  CHECK(std::filesystem::exists(dir / "tiny" / "solution_0002.pvtu"));
  CHECK(!std::filesystem::exists(dir / "tiny" / "eigenvalues.csv"));  // off by default
  {
    std::ofstream f(dir / "eigen.toml");
    f << read_text(dir / "tiny.toml") << "eigenvalues = 2\n";
  }
  const std::string eigen_scene = "\"" + (dir / "eigen.toml").string() + "\"";
  const Ran eig = run_command(exe + " " + eigen_scene + " --out \"" + (dir / "eigen").string() + "\"", dir / "eigen.log");
  INFO(eig.out);
  CHECK(eig.code == 0);
  CHECK(read_text(dir / "eigen" / "eigenvalues.csv").rfind("step,strain,gamma_mean,index,re,im,relative_error\n", 0) == 0);
  CHECK(std::filesystem::exists(dir / "eigen" / "eigenmode.csv"));
  CHECK(read_text(dir / "eigen" / "summary.json").find("\"crossing\": \"none\"") != std::string::npos);  // stable this early
  const Ran eig_ck = run_command(exe + " " + eigen_scene + " --checkpoint-every 1 --out \"" + (dir / "eigen_ck").string() + "\"",
                                 dir / "eigen_ck.log");
  CHECK(eig_ck.code == 2);
  CHECK(eig_ck.out.find("eigenvalues = 2 with --checkpoint-every 1") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "eigen_ck"));
  std::filesystem::remove_all(dir);
}
