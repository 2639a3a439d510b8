#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/scenario/scenario_config.h"
#include "sim/scenario/world_config.h"

/// Procedural dark rooms (scenario key world.generator): a room drawn from a seed within the
/// scenario's ranges, written as one self-contained MJCF file (builtin textures only).
namespace dve {

/// One piece of furniture as placed: a footprint rectangle on the floor, turned by yaw.
struct FurniturePiece {
  std::string name;  ///< MJCF body name, "furniture_<k>_<kind>"
  std::string kind;  ///< box | crate | table | shelf
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();     ///< footprint centre in W (x, y) [m]
  double yaw_rad = 0.0;                               ///< footprint heading about z_W [rad]
  Eigen::Vector2d half_extent_m = Eigen::Vector2d::Zero();  ///< footprint half sizes [m]
  double height_m = 0.0;                              ///< top above the floor [m]
};

struct GeneratedRoom {
  Eigen::Vector2d centre_W = Eigen::Vector2d::Zero();  ///< floor centre in W (x, y) [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();    ///< inner length (x), width (y), height
  std::vector<FurniturePiece> furniture;
  int lights = 0;    ///< ceiling lights light_1 .. light_<lights>
  std::string mjcf;  ///< the world model, complete
};

/// Where the scenario's reference takes the vehicle: the hand-held path, or the flown
/// reference from the start position through take-off and pattern, sampled every 50 ms
/// (at a walking pace or the flight's 0.5 m/s, 2.5-4 cm apart) [m, in W].
std::vector<Eigen::Vector3d> ReferencePathSamples(const Scenario& scenario);

/// Draws a room from config.seed alone (the same seed gives the same bytes). The room is centred
/// on `path_W` and every piece of furniture keeps config.path_clearance_m (horizontally) from
/// every path sample. Throws ConfigError naming the world.generator key when the smallest room
/// of the ranges cannot hold the path with that clearance.
GeneratedRoom GenerateRoom(const RoomGeneratorConfig& config,
                           const std::vector<Eigen::Vector3d>& path_W);

/// The scenario itself when world.generator is off. Otherwise writes its room to
/// `dir`/room.xml (atomically) and returns the scenario with world.model naming that file
/// (absolute) and the generator off: what the loop then loads.
Scenario WithGeneratedRoom(const Scenario& scenario, const std::string& dir);

/// What a run or export records as its scenario.yaml: the scenario as it ran, but with the
/// `original` world section when that one generated its room. The generator rebuilds the
/// same room.xml from it, wherever the folder has moved since (a run folder is renamed into
/// place once complete, which would leave a recorded path to room.xml stale).
Scenario AsRecorded(const Scenario& ran, const Scenario& original);

/// The file WithGeneratedRoom writes, in its folder.
inline constexpr const char* kGeneratedRoomFile = "room.xml";

}  // namespace dve
