// The XDMF 3 sidecar of a trajectory (run.h5 -> run.xdmf): what ParaView, VisIt
// and meshio open as an animated mesh.
//
// Each frame of a per-frame dataset (/positions, /velocities, /tension) is also
// reachable as a dataset of its own, /frames/<series>/<frame>: an HDF5 virtual
// dataset over that frame of the series, so it costs metadata, not a copy. The
// sidecar names those views, because no XDMF reader agrees on a way to select one
// frame of a larger dataset: meshio takes no hyperslab at all, ParaView's
// "XDMF Reader" no "file:/dataset|slab" selection, its Xdmf3 readers no
// HyperSlab item.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace springbok {

// The sidecar's path: the extension replaced by .xdmf ("run.h5" -> "run.xdmf").
std::string xdmf_path_for(const std::string& h5_path);

// Where the view of frame `frame` of `series` lives in the trajectory file.
std::string frame_view_path(const char* series, std::size_t frame);

struct XdmfLayout {
  std::string h5_file_name;  // the trajectory, named without its directory
  std::size_t n_masses = 0, n_springs = 0;
  std::vector<double> times;  // of every frame
};

// Writes the sidecar beside its destination and renames it over it, so a reader
// never sees half a file. Throws std::runtime_error naming the path.
void write_xdmf_sidecar(const std::string& xdmf_path, const XdmfLayout& layout);

}  // namespace springbok
