#include "runtime/io/output.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <iostream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/io/schema.hpp"

#ifndef GT_SOURCE_DIR
#define GT_SOURCE_DIR "."
#endif

namespace gt {

using std::numbers::pi;

// ================================================================ pointwise contact law

ContactForce contact_force(const ModelParams& p, const State& q, double theta) {
  return Model(p).contact(q, theta);
}

PolarData polar_data(const ModelParams& p, const State& q, int points) {
  if (points < 1) throw std::invalid_argument("polar data: points must be >= 1");
  const Model model(p);
  PolarData d;
  d.samples.reserve(static_cast<size_t>(points));
  double w_all = 0, w_contact = 0, fn_sum = 0;
  for (int i = 0; i < points; ++i) {
    const double th = 2 * pi * i / points;
    const ContactForce c = model.contact(q, th);
    const double w = 1 + p.chi * std::cos(2 * th);  // fabric shape (2.4); N/(2π) cancels
    w_all += w;
    if (c.mode != Mode::none) {
      w_contact += w;
      fn_sum += w * c.f_n;
    }
    d.samples.push_back({th, c, 0, 0});
  }
  d.mean_fn = w_contact > 0 ? fn_sum / w_contact : NAN;
  d.contact_fraction = w_all > 0 ? w_contact / w_all : 0;
  for (auto& s : d.samples) {
    const bool contact = s.c.mode != Mode::none;
    s.fn_scaled = contact ? s.c.f_n / d.mean_fn : 0.0;
    s.ft_scaled = contact ? s.c.f_t / d.mean_fn : 0.0;
  }
  return d;
}

// ================================================================ files

namespace {

// A path a signal handler may have to remove (async-signal-safe: a fixed buffer and a flag).
struct PendingPath {
  char path[4096];
  volatile std::sig_atomic_t set = 0;

  void arm(const std::string& p) {
    if (p.size() + 1 > sizeof path) throw OutputError("path too long: " + p);
    set = 0;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    std::memcpy(path, p.c_str(), p.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    set = 1;
  }
  void disarm() {
    std::atomic_signal_fence(std::memory_order_seq_cst);
    set = 0;
  }
  void remove_if_armed() const noexcept {
    if (set) ::unlink(path);
  }
};

PendingPath g_tmp;         // the temporary file being written (write_file_atomic, the probe)
PendingPath g_incomplete;  // summary.json of a run that has not finished (plots "pending")
std::atomic<pid_t> g_child{0};
volatile std::sig_atomic_t g_stderr_tty = 0;
static_assert(std::atomic<pid_t>::is_always_lock_free);

// Testing aid (GT_TEST_WRITE_DELAY_MS): a pause between writing a temporary file and renaming
// it, so that a test can interrupt a run while a temporary file exists.
long test_write_delay_ms() {
  static const long ms = [] {
    const char* e = std::getenv("GT_TEST_WRITE_DELAY_MS");
    return e && *e ? std::clamp(std::strtol(e, nullptr, 10), 0L, 60000L) : 0L;
  }();
  return ms;
}

void sleep_ms(long ms) noexcept {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

// Signals the child, gives it up to `grace_ms` to exit (it removes its own temporary files),
// then kills it; reaps it. Async-signal-safe.
void stop_child(pid_t c, int sig, long grace_ms) noexcept {
  ::kill(c, sig);
  for (long waited = 0;; waited += 10) {
    const pid_t r = ::waitpid(c, nullptr, WNOHANG);
    if (r == c || (r < 0 && errno != EINTR)) return;
    if (waited >= grace_ms) break;
    sleep_ms(10);
  }
  ::kill(c, SIGKILL);
  while (::waitpid(c, nullptr, 0) < 0 && errno == EINTR) {
  }
}

void signal_handler(int sig) {
  cleanup_pending_output(sig);
  const char* m = sig == SIGINT    ? "shearband: interrupted (SIGINT): temporary files removed, exit status 130\n"
                  : sig == SIGTERM ? "shearband: terminated (SIGTERM): temporary files removed, exit status 143\n"
                                   : "shearband: hung up (SIGHUP): temporary files removed, exit status 129\n";
  if (g_stderr_tty) {  // clear a progress line first
    const ssize_t c = ::write(STDERR_FILENO, "\r\033[K", 4);
    (void)c;
  }
  const ssize_t n = ::write(STDERR_FILENO, m, std::strlen(m));
  (void)n;
  ::_exit(128 + sig);  // 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP
}

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Blocks the cleanup signals while in scope (around fork, so that a child is never unknown to
// the handler).
class BlockSignals {
 public:
  BlockSignals() {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : kCleanupSignals) sigaddset(&s, sig);
    ::sigprocmask(SIG_BLOCK, &s, &old_);
  }
  ~BlockSignals() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }
  const sigset_t& old() const { return old_; }

 private:
  sigset_t old_;
};

}  // namespace

void cleanup_pending_output(int sig) noexcept {
  g_tmp.remove_if_armed();
  g_incomplete.remove_if_armed();
  const pid_t c = g_child.load();
  if (c > 0) stop_child(c, sig, 5000);
}

void install_interrupt_cleanup() {
  g_stderr_tty = ::isatty(STDERR_FILENO) == 1;
  struct sigaction sa {};
  sa.sa_handler = signal_handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : kCleanupSignals) sigaddset(&sa.sa_mask, sig);  // one cleanup at a time
  for (int sig : kCleanupSignals) ::sigaction(sig, &sa, nullptr);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::string final_name = path.string();
  const std::string tmp = final_name + ".tmp";
  auto fail = [&](const char* what) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    g_tmp.disarm();
    throw OutputError(std::string("cannot ") + what + " '" + tmp + "': " + err);
  };
  g_tmp.arm(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {  // each successful write makes progress; EINTR retries
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      errno = e;
      fail("write");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    fail("sync");
  }
  if (::close(fd) != 0) fail("close");
  if (const long ms = test_write_delay_ms()) sleep_ms(ms);
  if (std::rename(tmp.c_str(), final_name.c_str()) != 0) fail("rename");
  g_tmp.disarm();
}

void prepare_output_dir(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const std::string d = dir.string();
  const std::string need = "; --out must name a directory that can be created and written";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError("output directory '" + d + "' exists and is not a directory" + need);
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("output directory '" + d + "' cannot be created: " + ec.message() + need);
  // Unwritable output is found before any work is done: create and remove a probe file.
  const std::string probe = (dir / ".write_probe.tmp").string();
  g_tmp.arm(probe);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string err = std::strerror(errno);
    g_tmp.disarm();
    throw OutputError("output directory '" + d + "' is not writable: " + err + need);
  }
  ::close(fd);
  ::unlink(probe.c_str());
  g_tmp.disarm();
  // Temporary files of an earlier run that was killed (SIGKILL leaves them): <file>.tmp of a
  // result file. Two runs into one directory at the same time are not supported.
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    for (const std::string x : {".csv.tmp", ".json.tmp", ".png.tmp", ".toml.tmp"})
      if (f.size() > x.size() && f.compare(f.size() - x.size(), x.size(), x) == 0) stale.push_back(e.path());
  }
  for (const auto& f : stale) fs::remove(f, ec);
}

// ================================================================ JSON and CSV text

namespace {

struct J {
  enum class T { null, boolean, number, string, array, object } t = T::null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<J> a;
  std::vector<std::pair<std::string, J>> o;

  static J null() { return {}; }
  static J boolean(bool v) {
    J j;
    j.t = T::boolean;
    j.b = v;
    return j;
  }
  static J num(double v) {
    J j;
    if (std::isfinite(v)) {
      j.t = T::number;
      j.n = v;
    }
    return j;
  }
  static J str(std::string v) {
    J j;
    j.t = T::string;
    j.s = std::move(v);
    return j;
  }
  static J arr() {
    J j;
    j.t = T::array;
    return j;
  }
  static J obj() {
    J j;
    j.t = T::object;
    return j;
  }
  J& add(std::string k, J v) {
    o.emplace_back(std::move(k), std::move(v));
    return *this;
  }
  J& push(J v) {
    a.push_back(std::move(v));
    return *this;
  }
  const J* find(const std::string& k) const {
    for (const auto& [key, v] : o)
      if (key == k) return &v;
    return nullptr;
  }

  static void quote(std::string& out, const std::string& v) {
    out += '"';
    for (unsigned char c : v) {
      if (c == '"') out += "\\\"";
      else if (c == '\\') out += "\\\\";
      else if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c < 0x20) {
        char b[8];
        std::snprintf(b, sizeof b, "\\u%04x", c);
        out += b;
      } else out += char(c);
    }
    out += '"';
  }
  // Arrays of scalars stay on one line; objects and arrays of containers are indented.
  void dump(std::string& out, int indent) const {
    const std::string pad(static_cast<size_t>(indent + 2), ' '), end_pad(static_cast<size_t>(indent), ' ');
    switch (t) {
      case T::null: out += "null"; break;
      case T::boolean: out += b ? "true" : "false"; break;
      case T::number: out += format_double(n); break;
      case T::string: quote(out, s); break;
      case T::array: {
        const bool flat = std::all_of(a.begin(), a.end(), [](const J& x) { return x.t != T::array && x.t != T::object; });
        out += '[';
        for (size_t i = 0; i < a.size(); ++i) {
          out += i ? (flat ? ", " : ",\n" + pad) : (flat ? "" : "\n" + pad);
          a[i].dump(out, indent + 2);
        }
        if (!flat && !a.empty()) out += "\n" + end_pad;
        out += ']';
        break;
      }
      case T::object: {
        out += '{';
        for (size_t i = 0; i < o.size(); ++i) {
          out += (i ? ",\n" : "\n") + pad;
          quote(out, o[i].first);
          out += ": ";
          o[i].second.dump(out, indent + 2);
        }
        if (!o.empty()) out += "\n" + end_pad;
        out += '}';
        break;
      }
    }
  }
  std::string text() const {
    std::string out;
    dump(out, 0);
    return out + "\n";
  }
};

}  // namespace

std::string json_quote(const std::string& v) {
  std::string out;
  J::quote(out, v);
  return out;
}

namespace {

// CSV text, one row at a time (numbers in the shortest form that reads back exactly).
class Csv {
 public:
  explicit Csv(std::string_view header) : text_(header) { text_ += '\n'; }
  Csv& operator<<(double v) { return field(format_double(v)); }
  Csv& operator<<(std::string_view s) { return field(s); }
  void end_row() {
    text_ += '\n';
    first_ = true;
  }
  const std::string& text() const { return text_; }

 private:
  Csv& field(std::string_view s) {
    if (!first_) text_ += ',';
    if (s.find_first_of(",\"\n") == std::string_view::npos) {
      text_ += s;
    } else {  // RFC 4180 quoting
      text_ += '"';
      for (char c : s) {
        if (c == '"') text_ += '"';
        text_ += c;
      }
      text_ += '"';
    }
    first_ = false;
    return *this;
  }
  std::string text_;
  bool first_ = true;
};

std::string modes_text(const std::vector<Region>& regions) {
  // "mode:from-to" in degrees, space separated (no commas inside a CSV field).
  std::string o;
  for (const auto& r : regions) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s:%.4f-%.4f", o.empty() ? "" : " ", mode_name(r.mode), r.from * 180 / pi,
                  r.to * 180 / pi);
    o += b;
  }
  return o;
}

std::string curve_csv(const BifurcationCurve& c) {
  Csv o("inclination_deg,gamma,crossing");
  for (const auto& p : c.points) {
    o << p.inclination_deg << p.gamma << p.crossing;
    o.end_row();
  }
  return o.text();
}

std::string path_csv(const std::vector<PathState>& path) {
  Csv o("gamma,e11,e22,nu,sigma11,sigma22");
  for (const auto& st : path) {
    o << st.gamma() << st.e11 << st.e22 << st.ev.nu << st.ev.s[0] << st.ev.s[3];
    o.end_row();
  }
  return o.text();
}

std::string band_csv(const BandEvolution& b) {
  Csv o("gamma,thickness_diameters,beta,V1,V2,nu_centre,sigma11,sigma12,sigma21,sigma22,mu1,mu2,modes_centre");
  for (const auto& s : b.steps) {
    o << s.gamma << s.thickness_diameters << s.beta << s.V1 << s.V2 << s.nu_centre;
    for (double x : s.s_centre) o << x;
    o << modes_text(s.regions_centre);
    o.end_row();
  }
  return o.text();
}

std::string profile_csv(const BandEvolution& b, double R) {
  Csv o("y,omega,nu,y_diameters,e11,e12,e21,e22,k1,k2");
  for (size_t i = 0; i < b.y.size(); ++i) {
    o << b.y[i] << (i < b.omega.size() ? b.omega[i] : NAN) << (i < b.nu.size() ? b.nu[i] : NAN) << b.y[i] / (2 * R);
    for (size_t k = 0; k < 6; ++k) o << (i < b.q.size() ? b.q[i][k] : NAN);
    o.end_row();
  }
  return o.text();
}

// ω(y) at every record of the band evolution, long format (one row per step and grid point).
std::string profile_history_csv(const BandEvolution& b, double R) {
  Csv o("step,gamma,y,y_diameters,omega");
  for (size_t s = 0; s < b.steps.size(); ++s)
    for (size_t i = 0; i < b.y.size() && i < b.steps[s].omega.size(); ++i) {
      o << static_cast<double>(s) << b.steps[s].gamma << b.y[i] << b.y[i] / (2 * R) << b.steps[s].omega[i];
      o.end_row();
    }
  return o.text();
}

std::string polar_csv(const PolarData& d) {
  Csv o("theta_deg,fn_scaled,ft_scaled,mode,f_n,f_t,M");
  for (const auto& s : d.samples) {
    o << s.theta * 180 / pi << s.fn_scaled << s.ft_scaled << mode_name(s.c.mode) << s.c.f_n << s.c.f_t << s.c.M;
    o.end_row();
  }
  return o.text();
}

J params_json(const ModelParams& p, const Scene& sc) {
  J j = J::obj();
  for (const auto& [k, v] : p.describe()) {
    double x = 0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    const bool number = r.ec == std::errc() && r.ptr == v.data() + v.size() && !v.empty();
    j.add(k, number ? J::num(x) : J::str(v));  // law, f_initial_source and any other text
  }
  j.add("f_initial_spec", J::str(sc.f_initial.text()));
  return j;
}

J options_json(const Scene& sc) {
  const AnalysisOptions& a = sc.analysis;
  J j = J::obj();
  for (const auto& f : scene_analysis_fields()) {  // runtime/io/schema.hpp: every [analysis] key
    const FieldValue v = f.get(sc);
    if (const auto* d = std::get_if<double>(&v)) j.add(f.name, J::num(*d));
    else if (const auto* i = std::get_if<std::int64_t>(&v)) j.add(f.name, J::num(static_cast<double>(*i)));
    else if (const auto* b = std::get_if<bool>(&v)) j.add(f.name, J::boolean(*b));
    else if (const auto* t = std::get_if<std::string>(&v)) j.add(f.name, J::str(*t));
    else j.add(f.name, J::null());  // an unset optional key
  }
  const IterationLimits& l = a.limits;
  J lim = J::obj();
  lim.add("path_newton", J::num(l.path_newton))
      .add("path_secant", J::num(l.path_secant))
      .add("onset_brent", J::num(l.onset_brent))
      .add("onset_bisection", J::num(l.onset_bisection))
      .add("onset_band_side", J::num(l.onset_band_side))
      .add("minimiser", J::num(l.minimiser))
      .add("band_steps", l.band_steps > 0 ? J::num(static_cast<double>(l.band_steps)) : J::str("auto"));
  j.add("iteration_limits", lim);
  return j;
}

J polar_json(const PolarData& d, const std::string& file) {
  J j = J::obj();
  double w[4] = {0, 0, 0, 0};
  for (const auto& s : d.samples) w[static_cast<int>(s.c.mode)] += 1.0;
  const double n = d.samples.empty() ? 1.0 : static_cast<double>(d.samples.size());
  J modes = J::obj();
  for (Mode m : {Mode::none, Mode::slide_plus, Mode::slide_minus, Mode::stick})
    modes.add(mode_name(m), J::num(w[static_cast<int>(m)] / n));
  j.add("mean_fn", J::num(d.mean_fn)).add("contact_fraction", J::num(d.contact_fraction)).add("direction_fraction", modes);
  if (!file.empty()) j.add("file", J::str(file));
  return j;
}

std::string find_python(const RunSettings& st) {
  if (!st.python.empty()) return st.python;
  if (const char* e = std::getenv("GT_PYTHON"); e && *e) return e;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}
double find_plot_timeout(const RunSettings& st) {
  if (st.plot_timeout_s > 0) return st.plot_timeout_s;
  if (const char* e = std::getenv("GT_PLOT_TIMEOUT_S"); e && *e) {
    char* end = nullptr;
    const double v = std::strtod(e, &end);
    if (end != e && *end == 0 && v > 0 && std::isfinite(v)) return v;
  }
  return 600.0;
}
std::string find_plot_script(const RunSettings& st) {
  if (!st.plot_script.empty()) return st.plot_script;
  if (const char* e = std::getenv("GT_PLOT_SCRIPT"); e && *e) return e;
  return std::string(GT_SOURCE_DIR) + "/scripts/plot.py";
}

struct PlotOutcome {
  std::string status, message;
  std::vector<std::string> files;
};

// Runs `python script out_dir`; the script prints "wrote <file>" per PNG on stdout and exits
// with 3 when matplotlib cannot be imported.
PlotOutcome run_plot_script(const std::string& python, const std::string& script, const std::filesystem::path& dir,
                            double timeout_s) {
  PlotOutcome r;
  if (::access(script.c_str(), R_OK) != 0) {
    r.status = "failed";
    r.message = "plot script '" + script + "' not found";
    return r;
  }
  int fds[2];
  if (::pipe(fds) != 0) {
    r.status = "failed";
    r.message = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = -1;
  {
    // No signal between fork and g_child.store: the handler must know the child to stop it.
    const BlockSignals block;
    pid = ::fork();
    if (pid == 0) {
      for (int sig : kCleanupSignals) ::signal(sig, SIG_DFL);
      ::sigprocmask(SIG_SETMASK, &block.old(), nullptr);
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      const std::string d = dir.string();
      const char* argv[] = {python.c_str(), script.c_str(), d.c_str(), nullptr};
      ::execvp(python.c_str(), const_cast<char* const*>(argv));
      ::_exit(127);
    }
    if (pid > 0) g_child.store(pid);
  }
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    r.status = "failed";
    r.message = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  ::close(fds[1]);
  // Read its output until end of file or the deadline (a script that hangs, or a grandchild
  // that keeps the pipe open, must not hang the run).
  std::string out;
  char buf[4096];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int pr = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (pr < 0 && errno == EINTR) continue;
    if (pr < 0) break;
    if (pr == 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = -1;  // (not an exit status: a failed waitpid reads as a failure)
  if (timed_out) {
    stop_child(pid, SIGTERM, 5000);
  } else {
    // End of file: the script has closed its output; it exits now (bounded like the read).
    for (long waited = 0;; waited += 10) {
      const pid_t w = ::waitpid(pid, &status, WNOHANG);
      if (w == pid || (w < 0 && errno != EINTR)) break;
      if (waited >= 5000) {
        stop_child(pid, SIGTERM, 5000);
        timed_out = true;
        break;
      }
      sleep_ms(10);
    }
  }
  g_child.store(0);
  if (timed_out) {
    r.status = "failed";
    r.message = "plot script " + script + " did not finish within " + format_double(timeout_s) +
                " s ($GT_PLOT_TIMEOUT_S) and was stopped";
    return r;
  }
  size_t pos = 0;
  while (pos < out.size()) {
    const size_t e = out.find('\n', pos);
    const std::string line = out.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    if (line.rfind("wrote ", 0) == 0) r.files.push_back(line.substr(6));
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) {
    r.status = "ok";
  } else if (code == 3) {
    r.status = "skipped";
    r.message = "matplotlib is not available for " + python + "; CSV and JSON were written, PNGs were not";
  } else if (code == 127) {
    r.status = "skipped";
    r.message = "python '" + python + "' could not be run; CSV and JSON were written, PNGs were not";
  } else {
    r.status = "failed";
    r.message = "plot script " + script + " failed (exit status " + std::to_string(code) + ")";
  }
  return r;
}

std::string with_suffix(const std::string& base, const std::string& suffix, const std::string& ext) {
  return base + (suffix.empty() ? "" : "_" + suffix) + ext;
}

// The homogeneous path from γ = 0 to γ_end in steps of about path_dgamma (at most 2000 steps).
// A path solve that reaches its bound ends the series early and is reported through `limit`.
std::vector<PathState> homogeneous_path(const Model& model, const AnalysisOptions& a, double gamma_end,
                                        const std::function<void(const std::string&)>& warn,
                                        const std::string& label,
                                        const std::function<void(const LimitHit&)>& limit) {
  const BiaxialPath bp(model, a.lateral, a.limits);
  std::vector<PathState> path;
  PathState st = bp.at_e22(0.0, 0.0);
  path.push_back(st);
  if (!(gamma_end > 0)) return path;
  const int n = std::clamp(static_cast<int>(std::ceil(gamma_end / a.path_dgamma - 1e-9)), 1, 2000);
  for (int i = 1; i <= n; ++i) {
    const double g = gamma_end * i / n;
    try {
      st = bp.at_gamma(g, st);
    } catch (const IterationLimit& e) {
      limit(e.hit);
      break;
    } catch (const std::exception& e) {
      warn(label + "homogeneous path stopped at gamma = " + format_double(st.gamma()) + ": " + e.what());
      break;
    }
    path.push_back(st);
  }
  return path;
}

}  // namespace

// ================================================================ running a scene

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
  prepare_output_dir(out_dir);
  // A summary left by an earlier run into this directory would describe other data if this run
  // is interrupted: it goes first (this run's summary is written when its CSV files are).
  std::filesystem::remove(out_dir / "summary.json");
  std::filesystem::remove(out_dir / "timing.json");
  std::filesystem::remove(out_dir / "scene.toml");
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(out_dir / name, text);
    if (std::find(res.files.begin(), res.files.end(), name) == res.files.end()) res.files.push_back(name);
  };
  const SceneOutput& out = sc.output;
  const AnalysisOptions& a = sc.analysis;

  J runs = J::arr();
  J timing_runs = J::arr();
  Csv minima_csv((sc.sweep ? sc.sweep->parameter : std::string("case")) + ",label,inclination_deg,gamma,crossing");
  const size_t ncase = cases.size();
  for (size_t ci = 0; ci < ncase; ++ci) {
    const SceneCase& cs = cases[ci];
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
    J run = J::obj();
    run.add("label", J::str(cs.label)).add("suffix", J::str(cs.suffix));
    run.add("value", cs.value ? J::num(*cs.value) : J::null());
    run.add("parameters", params_json(cs.params, sc));
    J files = J::obj();
    J onset = J::obj(), band = J::obj();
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
      onset.add("shear_strain", J::num(curve.minimum.gamma))
          .add("inclination_deg", J::num(curve.minimum.inclination_deg))
          .add("crossing", J::str(curve.minimum.crossing))
          .add("path_gamma_end", J::num(curve.path_gamma_end))
          .add("path_end", J::str(curve.path_end));
      if (has_onset) {
        onset.add("e11", J::num(curve.onset.e11))
            .add("e22", J::num(curve.onset.e22))
            .add("nu", J::num(curve.onset.ev.nu))
            .add("sigma11", J::num(curve.onset.ev.s[0]))
            .add("sigma22", J::num(curve.onset.ev.s[3]));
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
        files.add("bifurcation_curve", J::str(f));
      }
      if (sc.polar && has_onset) {
        const PolarData pd = polar_data(cs.params, curve.onset.q(), sc.polar_points);
        std::string f;
        if (out.wants("polar_onset")) {
          f = with_suffix("polar_onset", cs.suffix, ".csv");
          write(f, polar_csv(pd));
          files.add("polar_onset", J::str(f));
        }
        run.add("polar_onset", polar_json(pd, f));
      }
      BandEvolution be;
      bool band_ran = false;
      if (!sc.band) {
        band.add("status", J::str("not_run"));
      } else if (!has_onset && !a.band_inclination_deg) {
        band.add("status", J::str("no_onset"));
      } else {
        try {
          be = band_evolution(model, a, curve, stage(w_curve, 1.0 - w_curve));
          band_ran = true;
          if (be.limit_hit) note_limit(*be.limit_hit);
        } catch (const IterationLimit& e) {
          note_limit(e.hit);
          band.add("status", J::str("iteration_limit")).add("message", J::str(e.what()));
        } catch (const std::exception& e) {
          fail_case(std::string("band evolution failed: ") + e.what());
          band.add("status", J::str("error")).add("message", J::str(e.what()));
        }
      }
      if (band_ran) {
        // The state at the band centre (y = 0; the grid is symmetric about it).
        size_t ic = 0;
        for (size_t i = 1; i < be.y.size(); ++i)
          if (std::abs(be.y[i]) < std::abs(be.y[ic])) ic = i;
        band.add("status", J::str(be.status)).add("inclination_deg", J::num(be.inclination_deg));
        if (!be.message.empty()) band.add("message", J::str(be.message));
        band.add("steps", J::num(static_cast<double>(be.steps.size())));
        if (!be.steps.empty()) {
          // An arrested band ends with a step of β² ≤ 0 (thickness NaN): report the last finite one.
          double tmin = NAN, tlast = NAN;
          for (const auto& s : be.steps)
            if (std::isfinite(s.thickness_diameters)) {
              tlast = s.thickness_diameters;
              tmin = std::isfinite(tmin) ? std::min(tmin, tlast) : tlast;
            }
          band.add("initial_shear_strain", J::num(be.steps.front().gamma))
              .add("final_shear_strain", J::num(be.steps.back().gamma))
              .add("thickness_diameters_initial", J::num(be.steps.front().thickness_diameters))
              .add("thickness_diameters_final", J::num(tlast))
              .add("thickness_diameters_min", J::num(tmin))
              .add("nu_centre_final", J::num(be.steps.back().nu_centre));
        } else {
          band.add("final_shear_strain", J::null()).add("thickness_diameters_final", J::null());
        }
        if (!be.omega.empty()) {
          double omax = 0;
          for (double w : be.omega) omax = std::max(omax, std::abs(w));
          band.add("omega_centre_final", J::num(be.omega[ic])).add("omega_max_abs", J::num(omax));
        }
        if (out.wants("band_evolution")) {
          const std::string f = with_suffix("band_evolution", cs.suffix, ".csv");
          write(f, band_csv(be));
          files.add("band_evolution", J::str(f));
        }
        if (out.wants("profile")) {
          const std::string f = with_suffix("profile", cs.suffix, ".csv");
          write(f, profile_csv(be, cs.params.R));
          files.add("profile", J::str(f));
        }
        if (out.wants("profile_history")) {
          const std::string f = with_suffix("profile_history", cs.suffix, ".csv");
          write(f, profile_history_csv(be, cs.params.R));
          files.add("profile_history", J::str(f));
        }
        if (sc.polar && ic < be.q.size()) {
          State qc = be.q[ic];
          // BandEvolution::q is the accumulated state; should a solver report increments since
          // onset instead, the void ratio (3.25) of the centre tells, and the onset state is added.
          const double nu0 = cs.params.nu0;
          auto nu_of = [&](const State& q) { return void_ratio(nu0, q[0], q[3]); };
          if (ic < be.nu.size() && std::abs(nu_of(qc) - be.nu[ic]) > 1e-9) {
            State q2 = qc;
            const State q0 = curve.onset.q();
            for (size_t k = 0; k < 6; ++k) q2[k] += q0[k];
            if (std::abs(nu_of(q2) - be.nu[ic]) < std::abs(nu_of(qc) - be.nu[ic])) qc = q2;
          }
          const PolarData pd = polar_data(cs.params, qc, sc.polar_points);
          std::string f;
          if (out.wants("polar_band")) {
            f = with_suffix("polar_band", cs.suffix, ".csv");
            write(f, polar_csv(pd));
            files.add("polar_band", J::str(f));
          }
          J pj = polar_json(pd, f);
          pj.add("shear_strain", be.steps.empty() ? J::null() : J::num(be.steps.back().gamma));
          run.add("polar_band", pj);
        }
      }
      if (out.wants("homogeneous_path")) {
        double g_end = a.path_gamma_max;
        if (band_ran && !be.steps.empty()) g_end = be.steps.front().gamma;
        else if (has_onset) g_end = curve.minimum.gamma;
        const auto path = homogeneous_path(model, a, g_end, warn, tag, note_limit);
        const std::string f = with_suffix("homogeneous_path", cs.suffix, ".csv");
        write(f, path_csv(path));
        files.add("homogeneous_path", J::str(f));
      }
    } catch (const OutputError&) {
      throw;  // a result file cannot be written: stop the run
    } catch (const std::filesystem::filesystem_error&) {
      throw;
    } catch (const IterationLimit& e) {
      note_limit(e.hit);
      run.add("error", J::str(e.what()));
    } catch (const std::exception& e) {
      fail_case(std::string("analysis failed: ") + e.what());
      run.add("error", J::str(e.what()));
    }
    // The case status, after label, suffix and value: "ok", "iteration_limit" (with which loop,
    // its bound and where) or "error".
    std::vector<std::pair<std::string, J>> head;
    head.emplace_back("status", J::str(limit ? "iteration_limit" : failed ? "error" : "ok"));
    if (limit) {
      J l = J::obj();
      l.add("loop", J::str(limit->loop))
          .add("limit", J::num(static_cast<double>(limit->limit)))
          .add("where", J::str(limit->where))
          .add("message", J::str(limit->message()));
      head.emplace_back("iteration_limit", l);
    }
    run.o.insert(run.o.begin() + 3, head.begin(), head.end());
    if (!band.find("status")) band.add("status", J::str("not_run"));
    if (!band.find("final_shear_strain")) band.add("final_shear_strain", J::null());
    if (!band.find("thickness_diameters_final")) band.add("thickness_diameters_final", J::null());
    if (!onset.find("shear_strain")) {
      onset.add("shear_strain", J::null()).add("inclination_deg", J::null()).add("crossing", J::str("none"));
    }
    run.add("onset", onset).add("band", band).add("files", files);
    // Wall-clock times go to timing.json only, so that summary.json is deterministic.
    J tr = J::obj();
    tr.add("label", J::str(cs.label)).add("suffix", J::str(cs.suffix));
    tr.add("timing_s", J::num(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_case).count()));
    timing_runs.push(tr);
    runs.push(run);
    if (settings.progress) settings.progress(static_cast<double>(ci + 1) / static_cast<double>(ncase), tag + "done");
  }
  if (sc.sweep && out.wants("bifurcation_curve")) write("sweep_minima.csv", minima_csv.text());
  write("scene.toml", to_toml(sc));  // the scene as run, every key resolved (runtime/io/schema.hpp)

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

  J summary = J::obj();
  summary.add("scene", J::str(out.name))
      .add("scene_source", J::str(sc.source))
      .add("description", J::str(sc.description))
      .add("program", J::str("shearband run"))
      .add("parameters", params_json(sc.model, sc))
      .add("options", options_json(sc))
      .add("status", J::str(res.errors.empty() ? "ok" : "failed"));  // per case: runs[i].status
  if (sc.sweep) {
    J sw = J::obj();
    sw.add("parameter", J::str(sc.sweep->parameter));
    J vals = J::arr();
    for (double v : sc.sweep->values) vals.push(J::num(v));
    sw.add("values", vals);
    J extra = J::arr();
    for (const auto& set : sc.sweep->extra) {
      J e = J::obj();
      for (const auto& [k, v] : set) e.add(k, J::num(v));
      extra.push(e);
    }
    sw.add("extra", extra);
    if (out.wants("bifurcation_curve")) sw.add("minima_file", J::str("sweep_minima.csv"));
    summary.add("sweep", sw);
  } else {
    summary.add("sweep", J::null());
  }
  summary.add("primary_run", J::num(static_cast<double>(primary)));
  summary.add("onset", *runs.a[primary].find("onset")).add("band", *runs.a[primary].find("band"));
  summary.add("runs", runs);
  J errs = J::arr();
  for (const auto& e : res.errors) errs.push(J::str(e));
  summary.add("errors", errs);

  const bool want_plots = settings.plots && out.plots;
  auto finish_summary = [&](const std::string& status, const std::string& message, const std::vector<std::string>& pngs) {
    J s = summary;
    J p = J::obj();
    p.add("status", J::str(status));
    if (!message.empty()) p.add("message", J::str(message));
    J pf = J::arr();
    for (const auto& f : pngs) pf.push(J::str(f));
    p.add("files", pf);
    s.add("plots", p);
    J warns = J::arr();
    for (const auto& w : res.warnings) warns.push(J::str(w));
    s.add("warnings", warns);
    std::vector<std::string> all = res.files;
    for (const auto& f : pngs) all.push_back(f);
    all.push_back("summary.json");
    J fl = J::arr();
    for (const auto& f : all) fl.push(J::str(f));
    s.add("files", fl);
    write_file_atomic(out_dir / "summary.json", s.text());
  };
  // timing.json: the wall-clock times (the one output that differs between two runs), written
  // just before the final summary.json.
  auto write_timing = [&] {
    J t = J::obj();
    t.add("scene", J::str(out.name))
        .add("note", J::str("wall-clock seconds: the whole run including plots, and each case's analysis and output"))
        .add("timing_s", J::num(elapsed()))
        .add("runs", timing_runs);
    write("timing.json", t.text());
  };

  std::vector<std::string> pngs;
  if (!want_plots) {
    res.plots_status = "disabled";
    write_timing();
    finish_summary("disabled", settings.plots ? "[output] plots = false" : "--no-plots", {});
  } else {
    // The plot script reads summary.json; until the final one replaces it, an interrupt removes it.
    g_incomplete.arm((out_dir / "summary.json").string());
    struct Disarm {
      ~Disarm() { g_incomplete.disarm(); }
    } disarm_on_exit;
    finish_summary("pending", "plotting", {});
    if (settings.progress) settings.progress(1.0, "plots");
    const PlotOutcome po =
        run_plot_script(find_python(settings), find_plot_script(settings), out_dir, find_plot_timeout(settings));
    res.plots_status = po.status;
    pngs = po.files;
    if (!po.message.empty()) warn(po.message);
    write_timing();
    finish_summary(po.status, po.message, pngs);
  }
  res.files.insert(res.files.end(), pngs.begin(), pngs.end());
  res.files.push_back("summary.json");
  res.seconds = elapsed();
  return res;
}

}  // namespace gt
