// VTK XML PolyData (.vtp) frames and .pvd collections, in ASCII.
#include "scenes/output/vtk_writer.hpp"

#include <cstdarg>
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
  write_array(f, "Int32", "species", 1, n, [&](std::FILE* g, std::size_t i) {
    put(g, " %u", static_cast<unsigned>(rows[i].species));
  });
  write_array(f, "Int32", "material", 1, n, [&](std::FILE* g, std::size_t i) {
    put(g, " %u", static_cast<unsigned>(rows[i].material));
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

// printf onto the end of out.
void append(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void append(std::string& out, const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  std::string longer(static_cast<std::size_t>(n) + 1, '\0');
  va_start(args, format);
  std::vsnprintf(longer.data(), longer.size(), format, args);
  va_end(args);
  out.append(longer.data(), static_cast<std::size_t>(n));
}

}  // namespace

std::string mesh_vtp(const Mesh& mesh) {
  // The active elements by kind of cell, each kind in element order.
  struct Cell {
    const Element* e;
    std::size_t index;
  };
  std::vector<Cell> verts, lines, polys;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.group >= 0 && static_cast<std::size_t>(e.group) < mesh.groups.size() && !mesh.groups[e.group].active)
      continue;
    (e.shape == Shape::Point ? verts : e.shape == Shape::Segment ? lines : polys).push_back({&e, i});
  }
  std::vector<const Cell*> cells;  // in the order of the file: verts, lines, polys
  for (const std::vector<Cell>* kind : {&verts, &lines, &polys})
    for (const Cell& c : *kind) cells.push_back(&c);
  std::size_t points = 0;
  for (const Cell* c : cells) points += static_cast<std::size_t>(vertex_count(c->e->shape));

  std::string out;
  append(out, "<?xml version=\"1.0\"?>\n");
  append(out, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  append(out, "  <PolyData>\n");
  append(out, "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"%zu\" NumberOfStrips=\"0\" "
              "NumberOfPolys=\"%zu\">\n", points, verts.size(), lines.size(), polys.size());
  append(out, "      <Points>\n");
  append(out, "        <DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Cell* c : cells)
    for (int k = 0; k < vertex_count(c->e->shape); ++k)
      append(out, "          %.17g %.17g %.17g\n", c->e->v[k].x, c->e->v[k].y, c->e->v[k].z);
  append(out, "        </DataArray>\n      </Points>\n");
  std::size_t first = 0;  // the first point of the next cell
  for (const auto& [tag, kind] : {std::pair<const char*, const std::vector<Cell>*>{"Verts", &verts},
                                  {"Lines", &lines},
                                  {"Polys", &polys}}) {
    if (kind->empty()) continue;
    append(out, "      <%s>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n", tag);
    std::size_t at = first;
    for (const Cell& c : *kind) {
      append(out, "         ");
      for (int k = 0; k < vertex_count(c.e->shape); ++k) append(out, " %zu", at++);
      append(out, "\n");
    }
    append(out, "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    std::size_t offset = 0;
    for (const Cell& c : *kind) {
      offset += static_cast<std::size_t>(vertex_count(c.e->shape));
      append(out, "          %zu\n", offset);
    }
    append(out, "        </DataArray>\n      </%s>\n", tag);
    first = at;
  }
  append(out, "      <CellData Scalars=\"group\">\n");
  append(out, "        <DataArray type=\"Int64\" Name=\"element\" format=\"ascii\">\n");
  for (const Cell* c : cells) append(out, "          %zu\n", c->index);
  append(out, "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"group\" format=\"ascii\">\n");
  for (const Cell* c : cells) append(out, "          %d\n", c->e->group);
  append(out, "        </DataArray>\n        <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  for (const Cell* c : cells) append(out, "          %.17g\n", c->e->radius);
  append(out, "        </DataArray>\n      </CellData>\n");
  append(out, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
  return out;
}

void write_pvd_datasets(const std::string& path, const std::vector<PvdDataSet>& datasets) {
  write_file_atomically(path, [&](std::FILE* f) {
    put(f, "<?xml version=\"1.0\"?>\n");
    put(f, "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    put(f, "  <Collection>\n");
    for (const PvdDataSet& d : datasets)
      put(f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" name=\"%s\" file=\"%s\"/>\n", d.time, d.part,
          xml_escaped(d.name).c_str(), xml_escaped(d.file).c_str());
    put(f, "  </Collection>\n</VTKFile>\n");
  });
}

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
