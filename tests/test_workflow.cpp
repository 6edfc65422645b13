// The users' workflow "change a contact law, regenerate": generate the cohesive law set into
// a temporary directory, build a program against those kernels (and the runtime and the
// reference libraries), and check it against the multiprecision reference with the same law.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

TEST_CASE("regenerate a law set into a temporary directory, build it and verify it", "[workflow]") {
  const fs::path tmp = fs::temp_directory_path() / ("gt_workflow_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string log = (tmp / "log.txt").string();
  const std::string gen = std::string(GT_GENERATOR_EXE) + " --law cohesive --namespace gt::generated_tmp --out " +
                          (tmp / "generated").string() + " > " + log + " 2>&1";
  REQUIRE(std::system(gen.c_str()) == 0);
  REQUIRE(fs::exists(tmp / "generated" / "cohesive" / "full.hpp"));
  REQUIRE_FALSE(fs::exists(tmp / "generated" / "paper"));  // only the law asked for

  const std::string exe = (tmp / "driver").string();
  // GT_CXX_FLAGS: the build's CMAKE_CXX_FLAGS (the sanitizer flags under the asan preset, which
  // the driver needs to link against the instrumented libraries).
  const std::string build = std::string(GT_CXX_COMPILER) + " " GT_CXX_FLAGS " -std=c++20 -O1 -w -I" +
                            (tmp / "generated").string() + " -I" GT_SOURCE_DIR " -I" GT_SOURCE_DIR "/runtime/include -I" GT_SOURCE_DIR "/verification/include " GT_SOURCE_DIR
                            "/tests/workflow/driver.cpp " GT_METHODS_LIB " " GT_CORE_LIB " " +
                            GT_REFERENCE_LIB " -lmpfr -lgmp -lquadmath -o " + exe + " >> " + log + " 2>&1";
  const int built = std::system(build.c_str());
  const int ran = built == 0 ? std::system((exe + " >> " + log + " 2>&1").c_str()) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  INFO(text.str());
  CHECK(built == 0);
  CHECK(ran == 0);
  if (built == 0 && ran == 0) fs::remove_all(tmp);
}
