// Checkpoint and restart of a biaxial run (verification/FE.md, "Restart"). <run dir>/checkpoint/:
//   mesh, mesh.info, mesh_fixed.data  the mesh and the last two converged solutions (CosseratFE::save)
//   cells.bin    the cell fields of the last two steps (the increment's reference and the one before)
//   scene.toml   the resolved scene the run belongs to
//   state.toml   written last: the path-following state, the run so far (every step's record, from
//                which load_displacement.csv's rows are written again), and the size and checksum
//                of every other file (and of itself)
// A checkpoint is written to checkpoint.new and renamed into place (checkpoint → checkpoint.old
// first, removed after), so that a kill leaves a complete one.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/fe/biaxial_fe.hpp"

namespace gt::fe {

struct RunCheckpoint {
  std::string scene;  // fe_to_toml of the scene
  LoadPath path;      // the state for the next step
  BiaxialRun run;     // steps, totals, band, field_steps, files and phase times so far
  std::vector<CellData> prev, before;
  CosseratFE::SavedState fe;
  int ranks = 0;      // of the run that saved it
  std::filesystem::path dir;  // read_checkpoint: the directory read
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Rank 0, after CosseratFE::save into dir: cells.bin, scene.toml and state.toml.
void write_checkpoint_files(const std::filesystem::path& dir, const RunCheckpoint& c);
// Swaps dir (a complete checkpoint.new) into <run_dir>/checkpoint (rank 0).
void commit_checkpoint(const std::filesystem::path& run_dir, const std::filesystem::path& dir);
// Reads <run_dir>/checkpoint (or checkpoint.old, which a kill between the renames leaves): every
// file's size and checksum first, then the state. Throws CheckpointError naming the directory,
// the file and what is wrong.
RunCheckpoint read_checkpoint(const std::filesystem::path& run_dir);
// Throws CheckpointError when `given` (fe_to_toml of scene_name) is another scene than `saved`
// (the checkpoint's in dir), naming the first line that differs.
void check_same_scene(const std::string& saved, const std::string& given, const std::filesystem::path& dir,
                      const std::string& scene_name);

// The cells as gather() sends them: 17 doubles each (x, y, 6 q, 6 s, ω, ν, material).
inline constexpr int kCellDoubles = 17;
std::vector<double> pack_cells(const std::vector<CellData>& cells);
std::vector<CellData> unpack_cells(const double* p, size_t n_cells);

}  // namespace gt::fe
