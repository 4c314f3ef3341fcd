// `tinydem render DIR [--out DIR2] [--size WxH] [--set camera.key=value ...]`:
// draws DIR/particles%06d.csv again as DIR2/frame%06d.png (DIR2 defaults to
// DIR). A directory of `tinydem run` holds render.toml, mesh%06d.csv,
// energy.csv (the times) and, when the pictures draw contacts, contacts%06d.csv:
// the redraw is the run's pictures byte for byte (species, material and the
// values of render.value come from the CSV columns). CSV frames of another tool get
// automatic framing and no mesh.
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/liggghts_dump.hpp"
#include "scenes/cli/commands.hpp"
#include "scenes/cli/options.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/output/contacts_file.hpp"
#include "scenes/output/pictures.hpp"

namespace tinydem {

namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string dir, out;
  std::array<int, 2> size{0, 0};
  std::vector<std::string> overrides;
};

// The time of each frame: column 1 of energy.csv, one row per frame from 0.
std::vector<double> frame_times(const std::string& path) {
  std::vector<double> times;
  std::error_code ec;
  if (!fs::exists(path, ec)) return times;
  std::istringstream in(read_file(path));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line.rfind("time", 0) != 0) throw InputError(path + ":1: expected a header starting with 'time'");
      continue;
    }
    if (line.empty()) continue;
    char* end = nullptr;
    const double t = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || (*end != ',' && *end != '\0' && *end != '\r') || !std::isfinite(t))
      throw InputError(path + ":" + std::to_string(n) + ": expected the time as the first column");
    times.push_back(t);
  }
  return times;
}

// Whether one of the --set overrides sets key ("render.value").
bool sets_key(const std::vector<std::string>& overrides, const std::string& key) {
  for (const std::string& o : overrides) {
    const std::string lhs = o.substr(0, o.find('='));
    const std::size_t first = lhs.find_first_not_of(" \t"), last = lhs.find_last_not_of(" \t");
    if (first != std::string::npos && lhs.substr(first, last - first + 1) == key) return true;
  }
  return false;
}

int render_frames(const RenderArgs& a) {
  std::error_code ec;
  if (!fs::exists(a.dir, ec)) throw InputError(a.dir + ": no such directory");
  if (!fs::is_directory(a.dir, ec)) throw InputError(a.dir + ": not a directory (expected the output directory of a run)");
  const auto frames = particle_frames(a.dir);  // CSV frames, or the LIGGGHTS dumps of an exported scene
  if (frames.empty())
    throw InputError(a.dir + ": no frames particles%06d.csv (expected the output directory of tinydem run, "
                             "or CSV frames x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz)");

  const std::string record = a.dir + "/render.toml";
  PictureKeys keys = read_picture_keys(record, a.overrides);
  // Colours by another quantity than the run's: its own range and label
  // (from the frames and the quantity) unless the overrides set them too.
  const bool new_quantity = sets_key(a.overrides, "render.value") || sets_key(a.overrides, "render.color_by");
  if (keys.render.color_by == "value" && new_quantity && !sets_key(a.overrides, "render.range")) keys.render.range.reset();
  if (sets_key(a.overrides, "render.value") && !sets_key(a.overrides, "render.value_name")) keys.render.value_name.reset();
  std::map<int, Mesh> meshes;  // from frame k on
  for (const auto& [k, path] : numbered_files(a.dir, "mesh", "csv")) meshes[k] = read_mesh_csv(path);
  const std::vector<double> times = frame_times(a.dir + "/energy.csv");

  // Defaults for what render.toml leaves out (everything, for another tool's frames).
  const ParticleTable first = read_particle_frame(frames.front().second);
  const ParticleTable last = frames.size() > 1 ? read_particle_frame(frames.back().second) : ParticleTable{};
  const Mesh no_mesh;
  auto mesh_at = [&](int frame) -> const Mesh& {
    auto it = meshes.upper_bound(frame);
    return it == meshes.begin() ? no_mesh : std::prev(it)->second;
  };
  const std::string name = fs::path(a.dir).lexically_normal().filename().string();
  const PictureDefaults defaults =
      data_defaults({&first, &last}, mesh_at(frames.front().first), name.empty() ? a.dir : name);
  const render::RenderSettings settings = picture_settings(keys, defaults, a.size, record);
  // Colours by value: render.value of each row, from the CSV columns as the run computed it.
  const std::optional<ParticleQuantity> quantity = colored_quantity(settings, value_quantity(keys.render, record));

  const std::string out = a.out.empty() ? a.dir : a.out;
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error(out + ": cannot create output directory: " + ec.message());
  // The force network and colours by force read each frame's contacts%06d.csv.
  std::map<int, std::string> contact_files;
  if (draws_contacts(settings)) {
    for (const auto& [k, path] : numbered_files(a.dir, "contacts", "csv")) contact_files[k] = path;
    if (contact_files.empty())
      std::fprintf(stderr,
                   "tinydem: warning: %s: no contacts%%06d.csv: the pictures show no contacts (a run writes them "
                   "with render.force_network, color_by = \"force\" or [output] contacts = true)\n",
                   a.dir.c_str());
  }
  render::Renderer renderer(settings);
  render::PngWorker worker;
  for (const auto& [k, path] : frames) {
    const ParticleColumns columns(k == frames.front().first ? first : read_particle_frame(path), quantity);
    render::FrameInput f = columns.input();
    std::vector<render::Contact> contacts;
    if (const auto c = contact_files.find(k); c != contact_files.end()) {
      contacts = picture_contacts(read_contacts_csv(c->second), columns.id, columns.x.size(), c->second);
      f.contacts = contacts;
    }
    f.mesh = &mesh_at(k);
    f.frame = k;
    f.has_time = k >= 0 && static_cast<std::size_t>(k) < times.size();
    f.time = f.has_time ? times[k] : 0;
    worker.submit(out + "/" + numbered_name("frame", k, "png"), renderer.render(f));
  }
  worker.finish();
  std::printf("tinydem: %zu frames drawn, %dx%d, into %s/frame%%06d.png\n", frames.size(), settings.width,
              settings.height, out.c_str());
  return 0;
}

}  // namespace

Command add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "draw a run's CSV frames DIR/particles%06d.csv again as PNG pictures");
  cmd->add_option("DIR", a->dir, "the directory of a run (or of CSV frames x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz)");
  cmd->add_option("--out", a->out, "where the pictures DIR2/frame%06d.png go (default DIR)")->option_text("DIR2");
  add_size(*cmd, a->size, "the pictures' size in pixels (default: the run's render.size)");
  add_set(*cmd, a->overrides, "change a key of [camera] or [render], as TOML (repeatable)");
  cmd->callback([a] {
    if (a->dir.empty()) throw InputError("expected the directory of a run (or of CSV frames)");
  });
  return [a] { return render_frames(*a); };
}

}  // namespace tinydem
