// Checkpoint files of a biaxial run (checkpoint.hpp).
#include "runtime/fe/checkpoint.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "runtime/io/atomic_file.hpp"
#include "runtime/io/json.hpp"  // json_quote: a TOML basic string has JSON's escapes

namespace gt::fe {

namespace fs = std::filesystem;

namespace {

constexpr int kFormat = 1;
// The files a checkpoint must hold besides state.toml (mesh_variable.data too if deal.II wrote one).
const char* const kRequired[] = {"mesh", "mesh.info", "mesh_fixed.data", "cells.bin", "scene.toml"};

// Each saved field named once: the writer and the reader go through the same table.
template <class T>
struct Fields {
  std::vector<std::pair<const char*, double T::*>> d;
  std::vector<std::pair<const char*, int T::*>> i;
  std::vector<std::pair<const char*, bool T::*>> b;
};

const Fields<LoadPath>& path_fields() {
  static const Fields<LoadPath> f{
      {{"strain", &LoadPath::strain}, {"ds", &LoadPath::ds}, {"dl", &LoadPath::dl}, {"dl_max", &LoadPath::dl_max}},
      {{"step", &LoadPath::step}, {"cuts", &LoadPath::cuts}, {"after_band", &LoadPath::after_band},
       {"arc_steps", &LoadPath::arc_steps}},
      {{"arc", &LoadPath::arc}}};
  return f;
}

const Fields<BiaxialRun>& run_fields() {
  static const Fields<BiaxialRun> f{
      {{"force_peak", &BiaxialRun::force_peak}, {"strain_at_peak", &BiaxialRun::strain_at_peak},
       {"band_strain", &BiaxialRun::band_strain}, {"band_gamma", &BiaxialRun::band_gamma},
       {"t_assembly", &BiaxialRun::t_assembly}, {"t_material", &BiaxialRun::t_material},
       {"t_solve", &BiaxialRun::t_solve}, {"t_output", &BiaxialRun::t_output}, {"t_total", &BiaxialRun::t_total}},
      {{"switch_step", &BiaxialRun::switch_step}, {"band_step", &BiaxialRun::band_step},
       {"newton_total", &BiaxialRun::newton_total}, {"cuts_total", &BiaxialRun::cuts_total},
       {"linear_total", &BiaxialRun::linear_total}},
      {{"band_formed", &BiaxialRun::band_formed}}};
  return f;
}

const Fields<StepRecord>& step_fields() {
  static const Fields<StepRecord> f{
      {{"strain", &StepRecord::strain}, {"delta", &StepRecord::delta}, {"force", &StepRecord::force},
       {"mean_sigma22", &StepRecord::mean_sigma22}, {"gamma_mean", &StepRecord::gamma_mean},
       {"omega_max", &StepRecord::omega_max}, {"residual", &StepRecord::residual}, {"seconds", &StepRecord::seconds},
       {"arc_length", &StepRecord::arc_length}},
      {{"step", &StepRecord::step}, {"newton", &StepRecord::newton}, {"cuts", &StepRecord::cuts},
       {"fallbacks", &StepRecord::fallbacks}},
      {}};
  return f;
}

const Fields<BandMeasure>& band_fields() {
  static const Fields<BandMeasure> f{
      {{"inclination_deg", &BandMeasure::inclination_deg}, {"inclination_folded_deg", &BandMeasure::inclination_folded_deg},
       {"thickness", &BandMeasure::thickness}, {"length", &BandMeasure::length}, {"peak", &BandMeasure::peak},
       {"background", &BandMeasure::background}, {"localisation", &BandMeasure::localisation},
       {"contrast", &BandMeasure::contrast}},
      {{"cells", &BandMeasure::cells}},
      {{"found", &BandMeasure::found}}};
  return f;
}

const Fields<Validity>& validity_fields() {
  static const Fields<Validity> f{
      {{"overlap_over_R", &Validity::overlap_over_R}, {"overlap_theta", &Validity::overlap_theta},
       {"coordination_number", &Validity::coordination_number}, {"contact_fraction", &Validity::contact_fraction},
       {"sliding_fraction", &Validity::sliding_fraction}, {"nu", &Validity::nu}, {"nu_to_min", &Validity::nu_to_min},
       {"nu_to_max", &Validity::nu_to_max}},
      {},
      {}};
  return f;
}

const Fields<CosseratFE::SavedState>& fe_fields() {
  using S = CosseratFE::SavedState;
  static const Fields<S> f{{{"lambda", &S::lambda}, {"lambda_prev", &S::lambda_prev}}, {}, {{"have_prev", &S::have_prev}}};
  return f;
}

// A TOML float that reads back exactly (nan and inf as TOML spells them).
std::string toml_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  std::string s = b;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a float, not an integer
  return s;
}

// "key = value" lines (a table's body) or "{key = value, ...}" (an inline table).
template <class T>
std::string fields_text(const T& v, const Fields<T>& f, bool inline_table) {
  std::vector<std::string> items;
  for (const auto& [k, m] : f.d) items.push_back(std::string(k) + " = " + toml_double(v.*m));
  for (const auto& [k, m] : f.i) items.push_back(std::string(k) + " = " + std::to_string(v.*m));
  for (const auto& [k, m] : f.b) items.push_back(std::string(k) + " = " + (v.*m ? "true" : "false"));
  std::string out = inline_table ? "{" : "";
  for (size_t n = 0; n < items.size(); ++n) out += inline_table ? (n ? ", " : "") + items[n] : items[n] + "\n";
  return inline_table ? out + "}" : out;
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw CheckpointError("cannot read " + p.string());
  std::ostringstream b;
  b << f.rdbuf();
  return b.str();
}

// The reader of state.toml: every value by its key, or a CheckpointError naming the key.
class StateReader {
 public:
  StateReader(const toml::table& root, std::string where) : root_(root), where_(std::move(where)) {}
  const toml::table& table(const toml::table& in, const char* key) const {
    const toml::table* t = in.get_as<toml::table>(key);
    if (!t) fail(std::string("no table [") + key + "]");
    return *t;
  }
  const toml::table& table(const char* key) const { return table(root_, key); }
  double number(const toml::table& t, const char* key) const {
    if (const auto* f = t.get_as<double>(key)) return f->get();
    if (const auto* i = t.get_as<int64_t>(key)) return static_cast<double>(i->get());
    fail(std::string("no number ") + key);
  }
  int integer(const toml::table& t, const char* key) const {
    const auto* i = t.get_as<int64_t>(key);
    if (!i) fail(std::string("no integer ") + key);
    return static_cast<int>(i->get());
  }
  bool boolean(const toml::table& t, const char* key) const {
    const auto* b = t.get_as<bool>(key);
    if (!b) fail(std::string("no true/false ") + key);
    return b->get();
  }
  std::string text(const toml::table& t, const char* key) const {
    const auto* s = t.get_as<std::string>(key);
    if (!s) fail(std::string("no string ") + key);
    return s->get();
  }
  const toml::array& array(const toml::table& t, const char* key) const {
    const auto* a = t.get_as<toml::array>(key);
    if (!a) fail(std::string("no array ") + key);
    return *a;
  }
  template <class T>
  void fields(const toml::table& t, T& v, const Fields<T>& f) const {
    for (const auto& [k, m] : f.d) v.*m = number(t, k);
    for (const auto& [k, m] : f.i) v.*m = integer(t, k);
    for (const auto& [k, m] : f.b) v.*m = boolean(t, k);
  }
  [[noreturn]] void fail(const std::string& what) const { throw CheckpointError(where_ + ": " + what); }

 private:
  const toml::table& root_;
  std::string where_;
};

std::string state_text(const fs::path& dir, const RunCheckpoint& c) {
  std::ostringstream o;
  o << "# shearband-fe checkpoint state (runtime/fe/checkpoint.hpp); written by the program\n";
  o << "format = " << kFormat << "\nranks = " << c.ranks << "\ncells = " << c.prev.size() << "\n";
  o << "field_steps = [";
  for (size_t i = 0; i < c.run.field_steps.size(); ++i) o << (i ? ", " : "") << c.run.field_steps[i];
  o << "]\nfiles = [";
  for (size_t i = 0; i < c.run.files.size(); ++i) o << (i ? ", " : "") << json_quote(c.run.files[i]);
  o << "]\n\n[fe]\n" << fields_text(c.fe, fe_fields(), false);
  o << "\n[path]\n" << fields_text(c.path, path_fields(), false);
  o << "\n[run]\n" << fields_text(c.run, run_fields(), false);
  o << "\n[checked]  # size and FNV-1a 64 of every other file\n";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "state.toml" && e.path().extension() != ".tmp") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string bytes = read_bytes(f);
    o << json_quote(f.filename().string()) << " = {size = " << bytes.size() << ", fnv1a = \"" << hex(fnv1a(bytes)) << "\"}\n";
  }
  for (const StepRecord& r : c.run.steps) {
    o << "\n[[steps]]\n" << fields_text(r, step_fields(), false) << "control = " << json_quote(r.control) << "\n";
    o << "increment = " << fields_text(r.increment, band_fields(), true) << "\n";
    o << "validity = " << fields_text(r.validity, validity_fields(), true) << "\n";
  }
  return o.str();
}

}  // namespace

std::vector<double> pack_cells(const std::vector<CellData>& cells) {
  std::vector<double> flat;
  flat.reserve(cells.size() * kCellDoubles);
  for (const auto& c : cells) {
    flat.insert(flat.end(), {c.x, c.y});
    flat.insert(flat.end(), c.q.begin(), c.q.end());
    flat.insert(flat.end(), c.s.begin(), c.s.end());
    flat.insert(flat.end(), {c.omega, c.nu, static_cast<double>(c.material)});
  }
  return flat;
}

std::vector<CellData> unpack_cells(const double* all, size_t n_cells) {
  std::vector<CellData> out(n_cells);
  for (size_t i = 0; i < n_cells; ++i) {
    const double* p = &all[i * kCellDoubles];
    CellData& c = out[i];
    c.x = p[0], c.y = p[1];
    std::copy(p + 2, p + 8, c.q.begin());
    std::copy(p + 8, p + 14, c.s.begin());
    c.omega = p[14], c.nu = p[15], c.material = static_cast<int>(p[16]);
  }
  return out;
}

void write_checkpoint_files(const fs::path& dir, const RunCheckpoint& c) {
  std::vector<double> cells = pack_cells(c.prev);
  const std::vector<double> before = pack_cells(c.before);
  cells.insert(cells.end(), before.begin(), before.end());
  write_file_atomic(dir / "cells.bin",
                    std::string_view(reinterpret_cast<const char*>(cells.data()), cells.size() * sizeof(double)));
  write_file_atomic(dir / "scene.toml", c.scene);
  const std::string body = state_text(dir, c);
  write_file_atomic(dir / "state.toml", "# fnv1a " + hex(fnv1a(body)) + "\n" + body);
}

void commit_checkpoint(const fs::path& run_dir, const fs::path& dir) {
  const fs::path cur = run_dir / "checkpoint", old = run_dir / "checkpoint.old";
  fs::remove_all(old);
  if (fs::exists(cur)) fs::rename(cur, old);
  fs::rename(dir, cur);
  fs::remove_all(old);
}

namespace {

// state.toml of a checkpoint directory, its own checksum checked, parsed.
toml::table read_state(const fs::path& dir, const std::string& where) {
  auto corrupt = [&](const std::string& what) { return CheckpointError(where + " is corrupt: " + what); };
  std::string text;
  try {
    text = read_bytes(dir / "state.toml");
  } catch (const CheckpointError&) {
    throw corrupt("no state.toml");
  }
  const size_t eol = text.find('\n');
  if (text.rfind("# fnv1a ", 0) != 0 || eol == std::string::npos || text.substr(8, eol - 8) != hex(fnv1a(text.substr(eol + 1))))
    throw corrupt("state.toml does not match its checksum");
  try {
    return toml::parse(text.substr(eol + 1), (dir / "state.toml").string());
  } catch (const toml::parse_error& e) {
    throw corrupt(std::string("state.toml: ") + std::string(e.description()));
  }
}

// Every file [checked] lists (the required ones among them) has its size and checksum.
void check_files(const toml::table& root, const fs::path& dir, const StateReader& rd, const std::string& where) {
  auto corrupt = [&](const std::string& what) { return CheckpointError(where + " is corrupt: " + what); };
  const toml::table& checked = rd.table(root, "checked");
  for (const char* name : kRequired)
    if (!checked.contains(name)) throw corrupt(std::string(name) + " is not listed in state.toml");
  for (const auto& [key, node] : checked) {
    const std::string name(key.str());
    const toml::table* t = node.as_table();
    if (!t) rd.fail("[checked] " + name + " is not a table");
    std::string bytes;
    try {
      bytes = read_bytes(dir / name);
    } catch (const CheckpointError&) {
      throw corrupt(name + " is missing");
    }
    const double size = rd.number(*t, "size");
    if (static_cast<double>(bytes.size()) != size)
      throw corrupt(name + " has " + std::to_string(bytes.size()) + " bytes, " + toml_double(size) + " written");
    if (hex(fnv1a(bytes)) != rd.text(*t, "fnv1a")) throw corrupt(name + " does not match its checksum");
  }
}

// The step records of [[steps]].
std::vector<StepRecord> read_steps(const toml::table& root, const StateReader& rd) {
  std::vector<StepRecord> out;
  if (const toml::array* steps = root.get_as<toml::array>("steps")) {
    for (const auto& n : *steps) {
      const toml::table* t = n.as_table();
      if (!t) rd.fail("a [[steps]] entry is not a table");
      StepRecord r;
      rd.fields(*t, r, step_fields());
      r.control = rd.text(*t, "control");
      rd.fields(rd.table(*t, "increment"), r.increment, band_fields());
      rd.fields(rd.table(*t, "validity"), r.validity, validity_fields());
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace

RunCheckpoint read_checkpoint(const fs::path& run_dir) {
  RunCheckpoint c;
  c.dir = run_dir / "checkpoint";
  if (!fs::is_directory(c.dir) && fs::is_directory(run_dir / "checkpoint.old")) c.dir = run_dir / "checkpoint.old";
  if (!fs::is_directory(c.dir))
    throw CheckpointError("--restart '" + run_dir.string() +
                          "': no checkpoint there (a run writes <out>/checkpoint with --checkpoint-every N)");
  const std::string where = "checkpoint '" + c.dir.string() + "'";
  const toml::table root = read_state(c.dir, where);
  const StateReader rd(root, where + ", state.toml");
  if (rd.integer(root, "format") != kFormat)
    rd.fail("format " + std::to_string(rd.integer(root, "format")) + ", this program reads " + std::to_string(kFormat));
  check_files(root, c.dir, rd, where);
  c.ranks = rd.integer(root, "ranks");
  rd.fields(rd.table("fe"), c.fe, fe_fields());
  rd.fields(rd.table("path"), c.path, path_fields());
  rd.fields(rd.table("run"), c.run, run_fields());
  for (const auto& n : rd.array(root, "field_steps")) c.run.field_steps.push_back(static_cast<int>(n.value_or(int64_t{-1})));
  for (const auto& n : rd.array(root, "files")) c.run.files.push_back(n.value_or(std::string()));
  c.run.steps = read_steps(root, rd);
  if (static_cast<int>(c.run.steps.size()) != c.path.step)
    rd.fail(std::to_string(c.run.steps.size()) + " step records for step " + std::to_string(c.path.step));
  const std::string cells = read_bytes(c.dir / "cells.bin");
  const size_t n = static_cast<size_t>(rd.integer(root, "cells"));
  if (cells.size() != 2 * n * kCellDoubles * sizeof(double))
    rd.fail("cells.bin holds " + std::to_string(cells.size()) + " bytes for 2 x " + std::to_string(n) + " cells");
  std::vector<double> flat(2 * n * kCellDoubles);
  std::memcpy(flat.data(), cells.data(), cells.size());
  c.prev = unpack_cells(flat.data(), n);
  c.before = unpack_cells(flat.data() + n * kCellDoubles, n);
  c.scene = read_bytes(c.dir / "scene.toml");
  return c;
}

void check_same_scene(const std::string& saved, const std::string& given, const fs::path& dir, const std::string& scene_name) {
  if (saved == given) return;
  std::istringstream a(saved), b(given);
  std::string la, lb;
  int line = 0;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    ++line;
    if (!ga && !gb) break;
    if (!ga) la = "(the end)";
    if (!gb) lb = "(the end)";
    if (la != lb || !ga || !gb) break;
  }
  throw CheckpointError("checkpoint '" + dir.string() + "' is of another scene: line " + std::to_string(line) +
                        " of the resolved scene is '" + la + "' there and '" + lb + "' in " + scene_name +
                        " (restart without a scene to continue the checkpoint's own)");
}

}  // namespace gt::fe
