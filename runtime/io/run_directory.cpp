// RunDirectory and plot_and_finish (run_directory.hpp).
#include "runtime/io/run_directory.hpp"

#include <algorithm>
#include <utility>

#include "runtime/io/atomic_file.hpp"
#include "runtime/io/interrupts.hpp"

namespace gt {

RunDirectory::RunDirectory(std::filesystem::path dir, const std::vector<std::string>& stale) : dir_(std::move(dir)) {
  prepare_output_dir(dir_);
  for (const auto& name : stale) std::filesystem::remove(dir_ / name);
}

void RunDirectory::write(const std::string& name, std::string_view text) {
  write_file_atomic(dir_ / name, text);
  if (std::find(files_.begin(), files_.end(), name) == files_.end()) files_.push_back(name);
}

PlotOutcome plot_and_finish(const std::filesystem::path& summary, bool want, const std::string& why,
                            const PlotRequest& plots, const std::function<void(const PlotOutcome&)>& finish,
                            const std::function<void()>& before_final) {
  if (!want) {
    const PlotOutcome none{"disabled", why, {}};
    if (before_final) before_final();
    finish(none);
    return none;
  }
  pending_summary().arm(summary.string());
  struct Disarm {
    ~Disarm() { pending_summary().disarm(); }
  } disarm_on_exit;
  finish({"pending", "plotting", {}});
  const PlotOutcome po = run_plot_script(plots.python, plots.script, summary.parent_path(), plots.timeout_s, plots.args);
  if (before_final) before_final();
  finish(po);
  return po;
}

Json plots_json(const std::string& status, const std::string& message, const std::vector<std::string>& pngs) {
  Json p = Json::obj();
  p.add("status", Json::str(status));
  if (!message.empty()) p.add("message", Json::str(message));
  Json pf = Json::arr();
  for (const auto& f : pngs) pf.push(Json::str(f));
  p.add("files", pf);
  return p;
}

}  // namespace gt
