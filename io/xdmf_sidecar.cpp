// A temporal collection with one grid per frame: springs as Polyline cells, that
// frame's positions as points, and per-frame attributes position and velocity
// (node) and tension (cell), with the static mass (node) and cable (cell). The
// position attribute repeats the points for readers that take a series' mesh
// from its first grid and only the attributes from the others (meshio). The
// .h5 is named without its directory, so the pair can be moved together.
#include "io/xdmf_sidecar.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace springbok {

namespace {

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string exact(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// An HDF5 DataItem; `type` and `precision` as XDMF and meshio both read them.
std::string data_item(const std::string& dims, const char* type, int precision,
                      const std::string& reference) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + reference + "</DataItem>";
}

std::string attribute(const char* name, const char* kind, const char* centre,
                      const std::string& item) {
  return std::string("        <Attribute Name=\"") + name + "\" AttributeType=\"" + kind +
         "\" Center=\"" + centre + "\">\n          " + item + "\n        </Attribute>\n";
}

void write_xdmf(std::ostream& out, const XdmfLayout& layout) {
  const std::string h5 = xml_escaped(layout.h5_file_name) + ":";
  const std::string n = std::to_string(layout.n_masses), s = std::to_string(layout.n_springs);
  const std::string points = n + " 3";
  // the same for every frame
  const std::string topology =
      "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" + s +
      "\" NodesPerElement=\"2\">\n          " +
      data_item(s + " 2", "Int", 4, h5 + "/springs") + "\n        </Topology>\n";
  const std::string statics =
      attribute("mass", "Scalar", "Node", data_item(n, "Float", 8, h5 + "/masses")) +
      attribute("cable", "Scalar", "Cell", data_item(s, "UInt", 1, h5 + "/cable"));

  out << "<?xml version=\"1.0\" ?>\n"
         "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
         "  <Domain>\n"
         "    <Grid Name=\"trajectory\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < layout.times.size(); ++f) {
    const std::string positions =
        data_item(points, "Float", 8, h5 + frame_view_path("positions", f));
    out << "      <Grid Name=\"frame " << f << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << exact(layout.times[f]) << "\"/>\n"
        << topology
        << "        <Geometry GeometryType=\"XYZ\">\n          " << positions
        << "\n        </Geometry>\n"
        << attribute("position", "Vector", "Node", positions)
        << attribute("velocity", "Vector", "Node",
                     data_item(points, "Float", 8, h5 + frame_view_path("velocities", f)));
    if (layout.n_springs > 0)
      out << attribute("tension", "Scalar", "Cell",
                       data_item(s, "Float", 8, h5 + frame_view_path("tension", f)));
    out << statics << "      </Grid>\n";
  }
  out << "    </Grid>\n"
         "  </Domain>\n"
         "</Xdmf>\n";
}

}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
  std::filesystem::path sidecar(h5_path);
  sidecar.replace_extension(".xdmf");
  // never the trajectory itself
  if (sidecar == std::filesystem::path(h5_path)) return h5_path + ".xdmf";
  return sidecar.string();
}

std::string frame_view_path(const char* series, std::size_t frame) {
  return std::string("/frames/") + series + "/" + std::to_string(frame);
}

void write_xdmf_sidecar(const std::string& xdmf_path, const XdmfLayout& layout) {
  const std::string temporary = xdmf_path + ".tmp";
  std::error_code error;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("trajectory sidecar " + xdmf_path + ": cannot create " + temporary);
    write_xdmf(out, layout);
    out.close();
    if (!out) {
      std::filesystem::remove(temporary, error);
      throw std::runtime_error("trajectory sidecar " + xdmf_path + ": cannot write " + temporary);
    }
  }
  std::filesystem::rename(temporary, xdmf_path, error);
  if (error) {
    const std::string reason = error.message();
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("trajectory sidecar " + xdmf_path + ": cannot rename " + temporary +
                             " into place (" + reason + ")");
  }
}

}  // namespace springbok
