// The rover as a 3D scene in Foxglove's published schemas (idl/foxglove/): frame transforms
// world -> ground (the slope) -> body, and one foxglove.SceneUpdate per frame with the body,
// the bogies, the wheels coloured by their normal force, normal-force arrows, the soil patch
// under the rover and the ruts the wheels left. The MCAP recording and the live view write the
// same bytes for the same step. Protobuf types stay inside: callers get serialized messages.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rovercosim/logger/step_record.hpp"

namespace rovercosim::logger {

/// What the scene needs to know of the rover and the ground, plain numbers (the runtime fills it
/// from the plant's parameters). Body frame: x forward, y left, z up, at the body origin.
struct SceneGeometry {
  double slope_rad = 0.0;                          ///< ground inclination about y (x uphill)
  double wheel_radius_m = 0.175, wheel_width_m = 0.15;
  std::array<double, 3> body_size_m{1.2, 0.6, 0.25};  ///< body box extents x y z
  /// Bogie pivots in the body frame, order starboard, port, rear (messages/rover.hpp).
  std::array<std::array<double, 3>, 3> bogie_pivot_m{};
  double force_scale_m_per_N = 0.0008;             ///< arrow length per newton of normal force
  double nominal_normal_force_N = 237.0;           ///< the colour scale's middle (weight / 6)
};

/// Frame ids of the scene.
inline constexpr const char* kSceneWorldFrame = "world";    ///< horizontal, z up
inline constexpr const char* kSceneGroundFrame = "ground";  ///< the slope: x uphill, z along the normal
inline constexpr const char* kSceneBodyFrame = "body";

/// Builds the scene frame after frame. Ruts are the wheel contact points of the frames built so
/// far, one per centimetre of travel (at most kMaxRutPoints per wheel, the oldest dropped).
class SceneBuilder {
 public:
  static constexpr std::size_t kMaxRutPoints = 2000;
  explicit SceneBuilder(const SceneGeometry& geometry) : g_(geometry) {}
  /// Serialized foxglove.FrameTransforms (world -> ground, ground -> body) at the step's time.
  std::string frameTransforms(const StepRecord& record) const;
  /// Serialized foxglove.SceneUpdate for the step; adds the step's contact points to the ruts.
  std::string sceneUpdate(const StepRecord& record);

 private:
  SceneGeometry g_;
  std::array<std::vector<std::array<double, 3>>, kWheelCount> ruts_;
};

/// What renderSceneFrame drew.
struct RenderedScene {
  double time_s = 0.0;        ///< simulation time of the frame drawn [s]
  std::size_t segments = 0;   ///< line segments drawn
};

/// Draws the scene frame of a recording nearest to `time_s` (negative: the last) into a PNG with
/// gnuplot: our own renderer of what a Foxglove 3D panel shows, every primitive (cubes, cylinders,
/// arrows, lines) as wire frames in the world frame, seen from `azimuth_deg` about the vertical
/// and `elevation_deg` above the horizon. Throws std::invalid_argument naming the file when it
/// holds no scene, std::runtime_error when gnuplot fails.
RenderedScene renderSceneFrame(const std::string& recording, double time_s, const std::string& png_path,
                               double azimuth_deg = 35.0, double elevation_deg = 25.0);

/// A channel schema as MCAP and the Foxglove WebSocket protocol carry it: the full message name
/// and a serialized google.protobuf.FileDescriptorSet.
struct ProtobufSchema {
  std::string name;
  std::string descriptor_set;
};
ProtobufSchema sceneUpdateSchema();
ProtobufSchema frameTransformsSchema();

}  // namespace rovercosim::logger
