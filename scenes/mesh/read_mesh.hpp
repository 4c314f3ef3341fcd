// Mesh files into mesh elements: OFF, STL (read_mesh.cpp), OBJ (obj.cpp),
// PLY (ply.cpp).
#pragma once
#include <string>
#include <vector>

#include "solver/mesh.hpp"

namespace tinydem {

// Reads an OFF, STL, OBJ or PLY mesh (by extension, case-insensitive) into
// elements with the given radius; OFF faces may have 1-4 vertices and an
// optional trailing integer that indexes radii (OBJ: f, l and p statements;
// PLY: faces of 3 or 4). Throws InputError naming file and line.
std::vector<Element> read_mesh_file(const std::string& path, double radius, const std::vector<double>& radii,
                                    int group);

}  // namespace tinydem
