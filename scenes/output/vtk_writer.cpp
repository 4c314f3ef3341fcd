// VTK XML PolyData (.vtp) frames and .pvd collections, in ASCII.
#include "scenes/output/vtk_writer.hpp"

#include <cstdio>
#include <functional>
#include <initializer_list>

#include "scenes/files/atomic_file.hpp"

namespace tinydem {
namespace {

// Writes one ASCII DataArray of count items, a line each, written by write_item(f, i).
void write_array(std::FILE* f, const char* type, const char* name, int components, std::size_t count,
                 const std::function<void(std::FILE*, std::size_t)>& write_item) {
  put(f, "        <DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"ascii\">\n", type,
      name, components);
  for (std::size_t i = 0; i < count; ++i) {
    put(f, "         ");
    write_item(f, i);
    put(f, "\n");
  }
  put(f, "        </DataArray>\n");
}

void put_values(std::FILE* f, std::initializer_list<double> values) {
  for (double v : values) put(f, " %.17g", v);
}

void write_points(std::FILE* f, const ParticleTable& rows) {
  put(f, "      <Points>\n");
  write_array(f, "Float64", "position", 3, rows.size(), [&](std::FILE* g, std::size_t i) {
    put_values(g, {rows[i].x.x, rows[i].x.y, rows[i].x.z});
  });
  put(f, "      </Points>\n");
}

void write_point_data(std::FILE* f, const ParticleTable& rows) {
  const std::size_t n = rows.size();
  put(f, "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  write_array(f, "Int64", "id", 1, n, [&](std::FILE* g, std::size_t i) {
    put(g, " %lld", static_cast<long long>(rows[i].id >= 0 ? rows[i].id : std::int64_t(i)));
  });
  write_array(f, "Float64", "radius", 1, n, [&](std::FILE* g, std::size_t i) { put_values(g, {rows[i].R}); });
  write_array(f, "Float64", "velocity", 3, n, [&](std::FILE* g, std::size_t i) {
    put_values(g, {rows[i].v.x, rows[i].v.y, rows[i].v.z});
  });
  write_array(f, "Float64", "angular_velocity", 3, n, [&](std::FILE* g, std::size_t i) {
    put_values(g, {rows[i].w.x, rows[i].w.y, rows[i].w.z});
  });
  write_array(f, "Float64", "orientation", 4, n, [&](std::FILE* g, std::size_t i) {
    put_values(g, {rows[i].q.w, rows[i].q.x, rows[i].q.y, rows[i].q.z});
  });
  put(f, "      </PointData>\n");
}

// One vertex cell per point, so that ParaView renders the points.
void write_verts(std::FILE* f, std::size_t n) {
  put(f, "      <Verts>\n");
  write_array(f, "Int64", "connectivity", 1, n, [](std::FILE* g, std::size_t i) { put(g, " %zu", i); });
  write_array(f, "Int64", "offsets", 1, n, [](std::FILE* g, std::size_t i) { put(g, " %zu", i + 1); });
  put(f, "      </Verts>\n");
}

// s with the characters that XML attribute values cannot hold escaped.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void write_particles_vtp(const std::string& path, const ParticleTable& rows) {
  write_file_atomically(path, [&](std::FILE* f) {
    const std::size_t n = rows.size();
    put(f, "<?xml version=\"1.0\"?>\n");
    put(f, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    put(f, "  <PolyData>\n");
    put(f, "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"0\" ", n, n);
    put(f, "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n");
    write_points(f, rows);
    write_point_data(f, rows);
    write_verts(f, n);
    put(f, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
  });
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  write_file_atomically(path, [&](std::FILE* f) {
    put(f, "<?xml version=\"1.0\"?>\n");
    put(f, "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    put(f, "  <Collection>\n");
    for (const auto& [time, file] : frames)
      put(f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"%s\"/>\n", time,
          xml_escaped(file).c_str());
    put(f, "  </Collection>\n</VTKFile>\n");
  });
}

}  // namespace tinydem
