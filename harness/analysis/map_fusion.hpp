#pragma once
// The fused map of a run (experiments with a `map:` section): paper 000's rule (a frame joins the map when
// the camera moved more than min_translation), voxel-downsampled, written as maps/*.ply, and optionally
// paper 003's greedy-projection mesh (maps/*_mesh.ply). The runner calls it through
// ExperimentFlags::write_map, since fusing clouds needs the point-cloud blocks above the runner's layer.
#include <string>

#include "harness/io/dataset.hpp"
#include "harness/runner/experiment.hpp"
#include "harness/runner/runner.hpp"

namespace rgbd {

/// Fuses the cell's estimated trajectory into a map at `path` and records its points, frames and
/// triangles in the cell.
void write_fused_map(const MapSettings& m, const Sequence& seq, CellResult& cell, const std::string& path);

}  // namespace rgbd
