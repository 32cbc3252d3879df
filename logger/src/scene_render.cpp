// renderSceneFrame (scene.hpp): the recorded 3D scene as gnuplot wire frames, for documents and
// for machines without a Foxglove viewer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "foxglove/FrameTransforms.pb.h"
#include "quaternion.hpp"
#include "foxglove/SceneUpdate.pb.h"
#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/logger/mcap_reader.hpp"
#include "rovercosim/logger/scene.hpp"
#include "rovercosim/logger/telemetry.hpp"

namespace rovercosim::logger {
namespace {

namespace fs = std::filesystem;
using detail::Vec;

/// A rigid transform: p_parent = t + R(q) p_child, q = w x y z.
struct Pose {
  Vec t{0.0, 0.0, 0.0};
  detail::Quat q{1.0, 0.0, 0.0, 0.0};
  Vec apply(const Vec& v) const {
    const Vec r = detail::rotate(q, v);
    return {t[0] + r[0], t[1] + r[1], t[2] + r[2]};
  }
  Pose then(const Pose& child) const { return {apply(child.t), detail::multiply(q, child.q)}; }  // this ∘ child
};

Pose poseOf(const foxglove::Pose& p) {
  return {{p.position().x(), p.position().y(), p.position().z()},
          {p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z()}};
}

int rgb(const foxglove::Color& c) {
  const auto channel = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return (channel(c.r()) << 16) | (channel(c.g()) << 8) | channel(c.b());
}

/// Line segments in the world frame, one gnuplot data block: "x y z colour" pairs.
class Segments {
 public:
  void add(const Vec& a, const Vec& b, int colour) {
    for (const Vec& p : {a, b}) {
      out_ << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << colour << '\n';
      for (int i = 0; i < 3; ++i) range_[i].add(p[i]);
    }
    out_ << "\n\n";
    ++count_;
  }
  std::string text() const { return out_.str(); }
  std::size_t count() const { return count_; }
  const ValueRange& range(int axis) const { return range_[axis]; }

 private:
  std::ostringstream out_;
  std::size_t count_ = 0;
  std::array<ValueRange, 3> range_;
};

void drawCube(const Pose& frame, const foxglove::CubePrimitive& c, Segments& s) {
  const Pose p = frame.then(poseOf(c.pose()));
  const Vec h{0.5 * c.size().x(), 0.5 * c.size().y(), 0.5 * c.size().z()};
  const auto corner = [&](int i) { return p.apply({(i & 1 ? h[0] : -h[0]), (i & 2 ? h[1] : -h[1]), (i & 4 ? h[2] : -h[2])}); };
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if (!(i & bit)) s.add(corner(i), corner(i | bit), rgb(c.color()));
    }
  }
}

void drawCylinder(const Pose& frame, const foxglove::CylinderPrimitive& c, Segments& s) {
  const Pose p = frame.then(poseOf(c.pose()));
  constexpr int kSides = 24;
  const double rx = 0.5 * c.size().x(), ry = 0.5 * c.size().y(), hz = 0.5 * c.size().z();
  const auto rim = [&](int k, double z) {
    const double a = 2.0 * M_PI * k / kSides;
    return p.apply({rx * std::cos(a), ry * std::sin(a), z});
  };
  for (int k = 0; k < kSides; ++k) {
    s.add(rim(k, -hz), rim(k + 1, -hz), rgb(c.color()));
    s.add(rim(k, hz), rim(k + 1, hz), rgb(c.color()));
    if (k % 4 == 0) s.add(rim(k, -hz), rim(k, hz), rgb(c.color()));
  }
}

void drawArrow(const Pose& frame, const foxglove::ArrowPrimitive& a, Segments& s) {
  const Pose p = frame.then(poseOf(a.pose()));
  const double length = a.shaft_length() + a.head_length();
  const double r = 0.5 * a.head_diameter();
  s.add(p.apply({0.0, 0.0, 0.0}), p.apply({length, 0.0, 0.0}), rgb(a.color()));
  for (const Vec& side : {Vec{0.0, r, 0.0}, Vec{0.0, -r, 0.0}, Vec{0.0, 0.0, r}, Vec{0.0, 0.0, -r}}) {
    s.add(p.apply({length, 0.0, 0.0}), p.apply({a.shaft_length(), side[1], side[2]}), rgb(a.color()));
  }
}

void drawLines(const Pose& frame, const foxglove::LinePrimitive& l, Segments& s) {
  const Pose p = frame.then(poseOf(l.pose()));
  const auto at = [&](int i) { return p.apply({l.points(i).x(), l.points(i).y(), l.points(i).z()}); };
  const bool list = l.type() == foxglove::LinePrimitive::LINE_LIST;
  for (int i = 0; i + 1 < l.points_size(); i += list ? 2 : 1) s.add(at(i), at(i + 1), rgb(l.color()));
  if (l.type() == foxglove::LinePrimitive::LINE_LOOP && l.points_size() > 2) s.add(at(l.points_size() - 1), at(0), rgb(l.color()));
}

/// The scene and transforms messages of the frame nearest `time_s` (negative: the last).
std::pair<foxglove::SceneUpdate, foxglove::FrameTransforms> frameAt(const std::string& path, double time_s,
                                                                    double& frame_time_s) {
  const McapReadResult file = readMcapFile(path);
  std::uint16_t scene = 0, tf = 0;
  for (const auto& [id, ch] : file.channels) {
    if (ch.topic == kTopicScene) scene = id;
    if (ch.topic == kTopicTransforms) tf = id;
  }
  const McapMessage* best = nullptr;
  const auto target = time_s < 0.0 ? std::numeric_limits<double>::infinity() : time_s * 1e9;
  for (const McapMessage& m : file.messages) {
    if (m.channel_id != scene || scene == 0) continue;
    if (!best || std::abs(static_cast<double>(m.log_time_ns) - target) <= std::abs(static_cast<double>(best->log_time_ns) - target)) best = &m;
  }
  if (!best) throw std::invalid_argument(path + ": holds no 3D scene (channel " + std::string(kTopicScene) + ")");
  std::pair<foxglove::SceneUpdate, foxglove::FrameTransforms> out;
  if (!out.first.ParseFromString(best->data)) throw std::invalid_argument(path + ": undecodable scene message");
  for (const McapMessage& m : file.messages) {
    if (m.channel_id == tf && m.sequence == best->sequence) out.second.ParseFromString(m.data);
  }
  frame_time_s = static_cast<double>(best->log_time_ns) * 1e-9;
  return out;
}

}  // namespace

RenderedScene renderSceneFrame(const std::string& recording, double time_s, const std::string& png_path,
                               double azimuth_deg, double elevation_deg) {
  RenderedScene r;
  const auto [scene, transforms] = frameAt(recording, time_s, r.time_s);
  std::map<std::string, Pose> frames{{kSceneWorldFrame, Pose{}}};
  for (int pass = 0; pass < 2; ++pass) {  // parents first, in any order of the message
    for (const auto& t : transforms.transforms()) {
      const auto parent = frames.find(t.parent_frame_id());
      if (parent == frames.end()) continue;
      frames[t.child_frame_id()] = parent->second.then(
          {{t.translation().x(), t.translation().y(), t.translation().z()},
           {t.rotation().w(), t.rotation().x(), t.rotation().y(), t.rotation().z()}});
    }
  }
  Segments s;
  for (const auto& e : scene.entities()) {
    const auto f = frames.find(e.frame_id());
    const Pose frame = f == frames.end() ? Pose{} : f->second;
    for (const auto& c : e.cubes()) drawCube(frame, c, s);
    for (const auto& c : e.cylinders()) drawCylinder(frame, c, s);
    for (const auto& a : e.arrows()) drawArrow(frame, a, s);
    for (const auto& l : e.lines()) drawLines(frame, l, s);
  }
  r.segments = s.count();
  // The scene's middle, and the same scale on all axes (a 4.4 m box of view around the rover).
  const Vec mid = frames.count(kSceneBodyFrame) ? frames[kSceneBodyFrame].t : Vec{0.0, 0.0, 0.0};
  const std::string script_path = png_path + ".gp";
  {
    std::ofstream gp(script_path);
    char title[256];
    std::snprintf(title, sizeof title, "rovercosim 3D scene at t = %.2f s (world frame; rovercosim telemetry scene)", r.time_s);
    gp << "set terminal pngcairo size 1200,800 font ',11'\nset output " << gnuplotQuoted(png_path) << '\n'
       << "$segments << EOD\n" << s.text() << "EOD\n"
       << "set title " << gnuplotQuoted(title) << "\nset view " << 90.0 - elevation_deg << ',' << azimuth_deg << ", 1.6\n"
       << "set view equal xyz\nset xyplane at " << mid[2] - 1.0 << "\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
       << "set zlabel 'z [m]' rotate\nunset key\nset grid\n"
       << "set xrange [" << mid[0] - 2.2 << ':' << mid[0] + 2.2 << "]\nset yrange [" << mid[1] - 2.2 << ':' << mid[1] + 2.2
       << "]\nset zrange [" << mid[2] - 1.0 << ':' << mid[2] + 1.2 << "]\n"
       << "splot $segments using 1:2:3:4 with lines lw 1.5 lc rgb variable\n";
  }
  runGnuplot(script_path);
  std::error_code ec;
  fs::remove(script_path, ec);
  return r;
}

}  // namespace rovercosim::logger
