// The protocol of a run's output directory, one for `shearband run`, `shearband layer` and
// shearband-fe: the directory prepared (created, probed, a killed run's temporaries removed),
// every result file written atomically and listed, and summary.json last: "pending" while the
// plot script runs on the directory (an interrupt removes it), then final with the plots' outcome.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/io/json.hpp"
#include "runtime/io/plot_runner.hpp"

namespace gt {

class RunDirectory {
 public:
  // prepare_output_dir(dir) (throws OutputError), then removes `stale`: files of an earlier run
  // into dir that would describe other data if this run stops early.
  explicit RunDirectory(std::filesystem::path dir, const std::vector<std::string>& stale = {});
  const std::filesystem::path& path() const { return dir_; }
  // `name` written atomically (write_file_atomic) and listed in files() once.
  void write(const std::string& name, std::string_view text);
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> files_;
};

// The plot script of a run and its command line: `python script dir args...`.
struct PlotRequest {
  std::string python;  // find_python
  std::string script;  // find_plot_script, or a program's own script
  double timeout_s = 600;
  std::vector<std::string> args;
};

// The plots, then the final summary: without plots (want false) finish({"disabled", why}) once;
// with them finish({"pending", "plotting"}) first (the script reads it; an interrupt meanwhile
// removes it), the script, then finish(outcome). before_final runs just before the final
// summary (timing.json). Returns the outcome ("disabled" without plots).
PlotOutcome plot_and_finish(const std::filesystem::path& summary, bool want, const std::string& why,
                            const PlotRequest& plots, const std::function<void(const PlotOutcome&)>& finish,
                            const std::function<void()>& before_final = {});

// summary.json's "plots": the plot runner's status, its message (if any) and the PNGs written.
Json plots_json(const std::string& status, const std::string& message, const std::vector<std::string>& pngs);

}  // namespace gt
