#pragma once
// Where a session's frames come from (session.hpp): the simulator robot, a recording, later
// the ROS topics. A source is an object the session drives from a thread of its own: it asks
// for the next frame, pushes it to the runtime and, for a lockstep source, hands back what the
// runtime made of it before asking again.
#include <optional>
#include <string>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/runtime/snapshot.hpp"
#include "vtr/runtime/stereo_input.hpp"

namespace vtr::session {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// What it is, in a few words ("simulator paper-route", "recording DIR").
  virtual std::string describe() const = 0;
  /// The rectified stereo camera.
  virtual camera::StereoRig rig() const = 0;
  /// The camera's mount on the vehicle, T_v_c, when the source knows it.
  virtual std::optional<geometry::Transform> mount() const = 0;
  /// The next frame, when it is due (a paced source waits); nothing when the source has
  /// ended (the last frame of a recording, the end of a scripted drive) or was interrupted.
  /// Throws for a frame it cannot make (an unreadable image): the session stops on it.
  virtual std::optional<runtime::StereoInput> next() = 0;
  /// A lockstep source (the deterministic simulator) makes each frame from the runtime's
  /// answer to the one before: the session waits until a frame is processed, then calls
  /// afterFrame with the snapshot before it asks for the next.
  virtual bool lockstep() const { return false; }
  /// Whether the commands the runtime sends move the camera (a robot, the simulator), or the
  /// frames were recorded and move as they were driven then. Only then does a repeat take the
  /// commanded motion as visual odometry's prior (repeat.odometry.use_command).
  virtual bool executesCommands() const { return false; }
  virtual void afterFrame(const runtime::Snapshot& /*processed*/) {}
  /// Makes a next() that waits return soon (the session is stopping). Any thread.
  virtual void interrupt() {}
  /// Called on the source thread when the session stops: release what belongs to that
  /// thread (the simulator's GL context).
  virtual void close() {}
};

}  // namespace vtr::session
