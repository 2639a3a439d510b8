#include "sim/world/room_generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "sim/control/flight_reference.h"
#include "sim/control/handheld_path.h"
#include "sim/output/atomic_file.h"
#include "sim/random/random_stream.h"

namespace dve {
namespace {

constexpr double kSampleStepS = 0.05;
constexpr double kWallGapM = 0.02;    // furniture stands this far off the walls
constexpr double kPieceGapM = 0.10;   // and this far from its neighbours (footprint boxes)
constexpr double kCeilingGapM = 0.3;  // the path stays this far below the ceiling
constexpr int kPlacementTries = 200;  // positions tried per piece before it is left out
constexpr double kDegPerRad = 180.0 / M_PI;

double Draw(RandomStream& random, const UniformRange& range) {
  return range.min + (range.max - range.min) * random.Uniform01();
}

int Draw(RandomStream& random, const CountRange& range) {
  const auto span = static_cast<std::uint64_t>(range.max - range.min + 1);
  return range.min + static_cast<int>(random.NextU64() % span);
}

// Fixed-point numbers, so the bytes depend on the values alone.
std::string Num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value == 0.0 ? 0.0 : value);  // no "-0.0000"
  return text;
}

std::string Nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + Num(v);
  return out;
}

// ---- the path and the room around it ----

struct Bounds2 {
  Eigen::Vector2d lo, hi;
  bool Contains(const Bounds2& inner) const {
    return (inner.lo.array() >= lo.array()).all() && (inner.hi.array() <= hi.array()).all();
  }
  bool Overlaps(const Bounds2& other) const {
    return (lo.array() < other.hi.array()).all() && (other.lo.array() < hi.array()).all();
  }
};

// The least room side that holds `span` of path with `clearance` to both walls; throws
// naming `key` when the range's smallest draw is below it.
void RequireRoomHolds(const std::string& key, const UniformRange& range, double span,
                      double clearance, const std::string& axis) {
  const double needed = std::ceil((span + 2.0 * clearance) * 1000.0) / 1000.0;  // to the mm
  if (range.min < needed) {
    throw ConfigError("world.generator." + key + ".min",
                      "the path spans " + FormatValue(span) + " m along " + axis +
                          "; with path_clearance_m " + FormatValue(clearance) +
                          " the room needs at least " + FormatValue(needed) + " m, got " +
                          FormatValue(range.min));
  }
}

// ---- furniture ----

struct Footprint {
  Eigen::Vector2d p_W;
  double yaw_rad;
  Eigen::Vector2d half_extent_m;

  // Axis-aligned bounds of the turned rectangle, grown by `margin`.
  Bounds2 Bounds(double margin) const {
    const double c = std::abs(std::cos(yaw_rad)), s = std::abs(std::sin(yaw_rad));
    const Eigen::Vector2d h(c * half_extent_m.x() + s * half_extent_m.y() + margin,
                            s * half_extent_m.x() + c * half_extent_m.y() + margin);
    return {p_W - h, p_W + h};
  }
  // Horizontal distance from q_W to the rectangle (0 inside) [m].
  double DistanceTo(const Eigen::Vector2d& q_W) const {
    const Eigen::Vector2d q = Eigen::Rotation2Dd(-yaw_rad) * (q_W - p_W);
    return (q.cwiseAbs() - half_extent_m).cwiseMax(0.0).norm();
  }
};

// A piece drawn in its own frame (origin at the footprint centre on the floor): its footprint
// half sizes, its height and its box geoms.
struct PieceShape {
  std::string kind;
  Eigen::Vector2d half_extent_m;
  double height_m = 0.0;
  std::string geoms;  // MJCF <geom> lines, positions in the piece's frame
};

std::string Box(const Eigen::Vector3d& p, const Eigen::Vector3d& half, const std::string& material,
                double yaw_deg = 0.0) {
  std::string geom = "      <geom class=\"furniture\" pos=\"" + Nums({p.x(), p.y(), p.z()}) +
                     "\" size=\"" + Nums({half.x(), half.y(), half.z()}) + "\" material=\"" +
                     material + "\"";
  if (yaw_deg != 0.0) geom += " euler=\"0 0 " + Num(yaw_deg) + "\"";
  return geom + "/>\n";
}

PieceShape DrawBox(RandomStream& r) {
  const Eigen::Vector3d half(r.Uniform(0.15, 0.4), r.Uniform(0.15, 0.4), r.Uniform(0.15, 0.45));
  return {"box", half.head<2>(), 2.0 * half.z(), Box({0, 0, half.z()}, half, "cardboard")};
}

PieceShape DrawCrate(RandomStream& r) {
  const double side = r.Uniform(0.25, 0.45);
  const double half_z = side * r.Uniform(0.8, 1.1);
  PieceShape crate{"crate", {side, side}, 2.0 * half_z,
                   Box({0, 0, half_z}, {side, side, half_z}, "crate_wood")};
  if (r.Uniform01() < 0.5) {
    // A smaller crate on top, turned 8 deg: its corners stay within the lower one
    // (0.85 (cos 8 + sin 8) < 1).
    const double top = side * r.Uniform(0.6, 0.85);
    crate.geoms += Box({0, 0, 2.0 * half_z + top}, {top, top, top}, "crate_wood", 8.0);
    crate.height_m = 2.0 * (half_z + top);
  }
  return crate;
}

PieceShape DrawTable(RandomStream& r) {
  const Eigen::Vector2d half(r.Uniform(0.5, 0.9), r.Uniform(0.3, 0.5));
  const double top_z = r.Uniform(0.70, 0.78);
  PieceShape table{"table", half, top_z, ""};
  table.geoms += Box({0, 0, top_z - 0.02}, {half.x(), half.y(), 0.02}, "wood");
  const double leg_half_z = (top_z - 0.04) / 2.0;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      table.geoms += Box({sx * (half.x() - 0.05), sy * (half.y() - 0.05), leg_half_z},
                         {0.025, 0.025, leg_half_z}, "metal");
    }
  }
  if (r.Uniform01() < 0.5) {  // a box on the table
    const Eigen::Vector3d box(r.Uniform(0.08, 0.2), r.Uniform(0.08, 0.2), r.Uniform(0.06, 0.15));
    const Eigen::Vector2d at((half.x() - box.x()) * r.Uniform(-1, 1),
                             (half.y() - box.y()) * r.Uniform(-1, 1));
    table.geoms += Box({at.x(), at.y(), top_z + box.z()}, box, "cardboard");
    table.height_m = top_z + 2.0 * box.z();
  }
  return table;
}

PieceShape DrawShelf(RandomStream& r, double room_height_m) {
  const Eigen::Vector2d half(r.Uniform(0.16, 0.22), r.Uniform(0.4, 0.9));
  const double height = r.Uniform(1.4, std::min(2.0, room_height_m - 0.3));
  PieceShape shelf{"shelf", half, height, ""};
  for (double sy : {-1.0, 1.0}) {
    shelf.geoms += Box({0, sy * (half.y() - 0.02), height / 2.0}, {half.x(), 0.02, height / 2.0},
                       "metal");
  }
  const int boards = 3 + static_cast<int>(r.NextU64() % 3);
  const double pitch = (height - 0.1) / (boards - 1);
  for (int k = 0; k < boards; ++k) {
    const double z = 0.05 + k * pitch;
    shelf.geoms += Box({0, 0, z}, {half.x(), half.y() - 0.04, 0.015}, "wood");
    if (k + 1 == boards || r.Uniform01() < 0.4) continue;  // some boards stay empty
    const Eigen::Vector3d box(half.x() - 0.03, r.Uniform(0.1, 0.25),
                              r.Uniform(0.06, std::min(0.15, pitch / 2.0 - 0.03)));
    const double y = (half.y() - 0.05 - box.y()) * r.Uniform(-1, 1);
    shelf.geoms += Box({0, y, z + 0.015 + box.z()}, box,
                       r.Uniform01() < 0.5 ? "cardboard" : "plastic_dark");
  }
  return shelf;
}

PieceShape DrawPiece(RandomStream& r, double room_height_m) {
  switch (r.NextU64() % 4) {
    case 0: return DrawBox(r);
    case 1: return DrawCrate(r);
    case 2: return DrawTable(r);
    default: return DrawShelf(r, room_height_m);
  }
}

// ---- surfaces and lights ----

// A builtin 2-d texture and its material for one surface, its look drawn from `r`.
std::string SurfaceAssets(RandomStream& r, const std::string& name, const UniformRange& contrast,
                          bool floor) {
  const double grey = r.Uniform(floor ? 0.2 : 0.35, floor ? 0.6 : 0.8);
  const Eigen::Vector3d tint(r.Uniform(0.92, 1.08), r.Uniform(0.95, 1.05), r.Uniform(0.92, 1.08));
  const double c = Draw(r, contrast);
  const double other = grey + c <= 1.0 ? grey + c : grey - c;  // stays within [0, 1]
  const Eigen::Vector3d rgb1 = (grey * tint).cwiseMin(1.0);
  const Eigen::Vector3d rgb2 = (other * tint).cwiseMin(1.0).cwiseMax(0.0);
  const std::string colours = "rgb1=\"" + Nums({rgb1.x(), rgb1.y(), rgb1.z()}) + "\" ";
  const std::string second = Nums({rgb2.x(), rgb2.y(), rgb2.z()});
  std::string texture =
      "    <texture name=\"" + name + "\" type=\"2d\" width=\"64\" height=\"64\" ";
  switch (r.NextU64() % 3) {
    case 0:  // speckled plaster or carpet
      texture += "builtin=\"flat\" " + colours + "mark=\"random\" random=\"" +
                 Num(r.Uniform(0.02, 0.15)) + "\" markrgb=\"" + second + "\"/>\n";
      break;
    case 1:  // tiles with grout lines
      texture += "builtin=\"flat\" " + colours + "mark=\"edge\" markrgb=\"" + second + "\"/>\n";
      break;
    default:  // checkerboard
      texture += "builtin=\"checker\" " + colours + "rgb2=\"" + second + "\"/>\n";
      break;
  }
  const double tiles_per_m = r.Uniform(0.8, 3.0);
  return texture + "    <material name=\"" + name + "\" texture=\"" + name +
         "\" texrepeat=\"" + Nums({tiles_per_m, tiles_per_m}) +
         "\" texuniform=\"true\" specular=\"0.05\"/>\n";
}

// Ceiling lights on a jittered grid: `count` distinct cells of an nx x ny grid over the ceiling,
// each light within its cell, pointing down.
std::string CeilingLights(RandomStream& r, int count, const Eigen::Vector2d& centre,
                          const Eigen::Vector3d& size, const UniformRange& intensity) {
  const int nx = std::max(1, static_cast<int>(std::ceil(std::sqrt(count * size.x() / size.y()))));
  const int ny = (count + nx - 1) / nx;
  std::vector<int> cells(nx * ny);
  std::iota(cells.begin(), cells.end(), 0);
  for (int k = 0; k < count; ++k) {  // partial Fisher-Yates: the first `count` cells drawn
    const int pick = k + static_cast<int>(r.NextU64() % (cells.size() - k));
    std::swap(cells[k], cells[pick]);
  }
  const Eigen::Vector2d cell(size.x() / nx, size.y() / ny);
  const Eigen::Vector2d corner = centre - size.head<2>() / 2.0;
  std::string lights;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d index(cells[k] % nx, cells[k] / nx);
    const Eigen::Vector2d jitter(r.Uniform(-0.3, 0.3), r.Uniform(-0.3, 0.3));
    const Eigen::Vector2d p = corner + (index.array() + 0.5 + jitter.array()).matrix()
                                           .cwiseProduct(cell);
    const double level = Draw(r, intensity);
    const double warmth = r.Uniform(-0.05, 0.05);
    lights += "    <light name=\"light_" + std::to_string(k + 1) + "\" pos=\"" +
              Nums({p.x(), p.y(), size.z() - 0.1}) +
              "\" dir=\"0 0 -1\" directional=\"false\" cutoff=\"90\" exponent=\"1\" "
              "attenuation=\"1 0 0.15\" diffuse=\"" +
              Nums({level * (1 + warmth), level, level * (1 - warmth)}) +
              "\" specular=\"0.1 0.1 0.1\" ambient=\"0.03 0.03 0.03\" castshadow=\"" +
              (k == 0 ? "true" : "false") + "\"/>\n";
  }
  return lights;
}

// A plane facing into the room: centre, its x and y axes, half sizes.
std::string Plane(const std::string& name, const Eigen::Vector3d& p, const std::string& xyaxes,
                  double half_x, double half_y, const std::string& material,
                  const std::string& extra = "") {
  return "    <geom name=\"" + name + "\" type=\"plane\" pos=\"" + Nums({p.x(), p.y(), p.z()}) +
         "\" xyaxes=\"" + xyaxes + "\" size=\"" + Nums({half_x, half_y, 0.1}) +
         "\" material=\"" + material + "\"" + extra + "/>\n";
}

}  // namespace

std::vector<Eigen::Vector3d> ReferencePathSamples(const Scenario& scenario) {
  std::vector<Eigen::Vector3d> samples;
  auto sample = [&](double end_s, auto position_at) {
    const int steps = static_cast<int>(std::ceil(end_s / kSampleStepS));
    for (int k = 0; k <= steps; ++k) {
      samples.push_back(position_at(std::min(k * kSampleStepS, end_s)));
    }
  };
  if (scenario.reference.kind == "handheld") {
    const HandheldPath path(scenario.reference.handheld);
    sample(path.duration_s(), [&](double t) { return path.At(t).p_WB; });
  } else {
    const FlightReference reference =
        MakeFlightReference(scenario.reference, scenario.world.start_p_WB);
    sample(reference.end_time_s(), [&](double t) { return reference.At(t).p_W; });
  }
  return samples;
}

GeneratedRoom GenerateRoom(const RoomGeneratorConfig& config,
                           const std::vector<Eigen::Vector3d>& path_W) {
  if (path_W.empty()) throw std::invalid_argument("GenerateRoom: no path to keep clear");
  Eigen::Vector3d path_lo = path_W.front(), path_hi = path_W.front();
  for (const Eigen::Vector3d& p : path_W) {
    path_lo = path_lo.cwiseMin(p);
    path_hi = path_hi.cwiseMax(p);
  }
  const Eigen::Vector3d span = path_hi - path_lo;
  const double clearance = config.path_clearance_m;
  RequireRoomHolds("length_m", config.length_m, span.x(), clearance, "x");
  RequireRoomHolds("width_m", config.width_m, span.y(), clearance, "y");
  if (config.height_m.min < path_hi.z() + kCeilingGapM) {
    throw ConfigError("world.generator.height_m.min",
                      "the path climbs to " + FormatValue(path_hi.z()) + " m; the room needs at "
                      "least " + FormatValue(path_hi.z() + kCeilingGapM) + " m, got " +
                          FormatValue(config.height_m.min));
  }

  // One stream per aspect, so a change to one range leaves the others' draws as they were.
  RandomStream size_random(config.seed, "room.size");
  RandomStream surface_random(config.seed, "room.surfaces");
  RandomStream light_random(config.seed, "room.lights");
  RandomStream furniture_random(config.seed, "room.furniture");

  GeneratedRoom room;
  room.size_m = {Draw(size_random, config.length_m), Draw(size_random, config.width_m),
                 Draw(size_random, config.height_m)};
  // The path's box, placed at random within the room's slack.
  const Eigen::Vector2d slack = room.size_m.head<2>() - span.head<2>() -
                                Eigen::Vector2d::Constant(2.0 * clearance);
  room.centre_W = (path_lo + path_hi).head<2>() / 2.0 +
                  Eigen::Vector2d(size_random.Uniform(-0.5, 0.5) * slack.x(),
                                  size_random.Uniform(-0.5, 0.5) * slack.y());
  const Eigen::Vector2d half_room = room.size_m.head<2>() / 2.0;
  const Bounds2 floor{room.centre_W - half_room, room.centre_W + half_room};

  // Furniture, each piece at the first drawn pose clear of walls, neighbours and path.
  std::string bodies;
  std::vector<Bounds2> taken;
  const int wanted = Draw(furniture_random, config.furniture);
  for (int k = 0; k < wanted; ++k) {
    const PieceShape shape = DrawPiece(furniture_random, room.size_m.z());
    for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
      const Footprint at{{furniture_random.Uniform(floor.lo.x(), floor.hi.x()),
                          furniture_random.Uniform(floor.lo.y(), floor.hi.y())},
                         furniture_random.Uniform(0.0, 2.0 * M_PI),
                         shape.half_extent_m};
      if (!floor.Contains(at.Bounds(kWallGapM))) continue;
      const Bounds2 bounds = at.Bounds(kPieceGapM / 2.0);
      if (std::any_of(taken.begin(), taken.end(),
                      [&](const Bounds2& b) { return b.Overlaps(bounds); })) {
        continue;
      }
      if (std::any_of(path_W.begin(), path_W.end(), [&](const Eigen::Vector3d& p) {
            return at.DistanceTo(p.head<2>()) < clearance;
          })) {
        continue;
      }
      taken.push_back(bounds);
      FurniturePiece piece{"furniture_" + std::to_string(room.furniture.size() + 1) + "_" +
                               shape.kind,
                           shape.kind, at.p_W, at.yaw_rad, shape.half_extent_m, shape.height_m};
      bodies += "    <body name=\"" + piece.name + "\" pos=\"" +
                Nums({at.p_W.x(), at.p_W.y(), 0.0}) + "\" euler=\"0 0 " +
                Num(at.yaw_rad * kDegPerRad) + "\">\n" + shape.geoms + "    </body>\n";
      room.furniture.push_back(piece);
      break;
    }
  }

  room.lights = Draw(light_random, config.lights);
  const std::string lights =
      CeilingLights(light_random, room.lights, room.centre_W, room.size_m, config.light_intensity);

  std::string surfaces;
  for (const char* name : {"floor", "wall_east", "wall_west", "wall_north", "wall_south"}) {
    surfaces += SurfaceAssets(surface_random, std::string(name) + "_surface",
                              config.texture_contrast, name == std::string("floor"));
  }

  const double cx = room.centre_W.x(), cy = room.centre_W.y();
  const double hx = half_room.x(), hy = half_room.y(), h = room.size_m.z();
  std::string& xml = room.mjcf;
  xml += "<!--\n  Generated by dve's world.generator (seed " + std::to_string(config.seed) +
         "): a " + Num(room.size_m.x()) + " x " + Num(room.size_m.y()) + " x " + Num(h) +
         " m room centred at (" + Nums({cx, cy}) + ") in W,\n  " +
         std::to_string(room.furniture.size()) + " of " + std::to_string(wanted) +
         " pieces of furniture placed, " + std::to_string(room.lights) +
         " ceiling lights. The same configuration and seed give these bytes again.\n-->\n";
  xml += "<mujoco model=\"generated_room\">\n  <visual>\n"
         "    <headlight active=\"0\" ambient=\"0 0 0\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n"
         "    <quality shadowsize=\"2048\"/>\n  </visual>\n\n  <asset>\n";
  xml += surfaces;
  xml += "    <texture name=\"cardboard\" type=\"2d\" builtin=\"flat\" width=\"32\" height=\"32\" "
         "rgb1=\"0.62 0.47 0.30\" mark=\"random\" random=\"0.08\" markrgb=\"0.35 0.25 0.15\"/>\n"
         "    <texture name=\"wood\" type=\"2d\" builtin=\"checker\" width=\"128\" height=\"128\" "
         "rgb1=\"0.50 0.34 0.20\" rgb2=\"0.44 0.29 0.17\" mark=\"random\" random=\"0.05\" "
         "markrgb=\"0.3 0.2 0.1\"/>\n"
         "    <texture name=\"crate_wood\" type=\"2d\" builtin=\"flat\" width=\"64\" height=\"64\" "
         "rgb1=\"0.66 0.52 0.33\" mark=\"edge\" markrgb=\"0.32 0.22 0.12\"/>\n"
         "    <material name=\"cardboard\" texture=\"cardboard\" texrepeat=\"2 2\"/>\n"
         "    <material name=\"wood\" texture=\"wood\" texrepeat=\"4 4\"/>\n"
         "    <material name=\"crate_wood\" texture=\"crate_wood\" texrepeat=\"3 3\"/>\n"
         "    <material name=\"metal\" rgba=\"0.55 0.57 0.6 1\" specular=\"0.4\" "
         "shininess=\"0.6\"/>\n"
         "    <material name=\"plastic_dark\" rgba=\"0.1 0.1 0.12 1\" specular=\"0.2\"/>\n"
         "    <material name=\"ceiling\" rgba=\"0.85 0.85 0.85 1\" specular=\"0\"/>\n"
         "  </asset>\n\n  <default>\n    <default class=\"furniture\">\n"
         "      <geom type=\"box\" contype=\"1\" conaffinity=\"1\" condim=\"3\"/>\n"
         "    </default>\n  </default>\n\n  <worldbody>\n";
  xml += lights;
  // Planes face into the room: MuJoCo 2.2.2 lights per vertex and draws a plane as a grid, so
  // light falls off smoothly across it (as in models/dark_room.xml).
  xml += Plane("floor", {cx, cy, 0}, "1 0 0 0 1 0", hx, hy, "floor_surface");
  xml += Plane("wall_east", {cx + hx, cy, h / 2}, "0 -1 0 0 0 1", hy, h / 2, "wall_east_surface");
  xml += Plane("wall_west", {cx - hx, cy, h / 2}, "0 1 0 0 0 1", hy, h / 2, "wall_west_surface");
  xml += Plane("wall_north", {cx, cy + hy, h / 2}, "1 0 0 0 0 1", hx, h / 2,
               "wall_north_surface");
  xml += Plane("wall_south", {cx, cy - hy, h / 2}, "-1 0 0 0 0 1", hx, h / 2,
               "wall_south_surface");
  xml += Plane("ceiling", {cx, cy, h}, "1 0 0 0 -1 0", hx, hy, "ceiling",
               " contype=\"0\" conaffinity=\"0\"");
  xml += bodies;
  xml += "  </worldbody>\n</mujoco>\n";
  return room;
}

Scenario WithGeneratedRoom(const Scenario& scenario, const std::string& dir) {
  if (!scenario.world.generator.enabled) return scenario;
  const GeneratedRoom room =
      GenerateRoom(scenario.world.generator, ReferencePathSamples(scenario));
  const std::filesystem::path file =
      (std::filesystem::absolute(dir) / kGeneratedRoomFile).lexically_normal();
  WriteFileAtomically(file, room.mjcf);
  Scenario generated = scenario;
  generated.world.model = file.string();
  generated.world.generator.enabled = false;
  return generated;
}

Scenario AsRecorded(const Scenario& ran, const Scenario& original) {
  Scenario recorded = ran;
  if (original.world.generator.enabled) recorded.world = original.world;
  return recorded;
}

}  // namespace dve
