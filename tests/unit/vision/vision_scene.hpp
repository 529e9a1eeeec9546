// Test support: a kinematic closed loop of the VisionPipeline on the simulated RGB-D camera (the
// camera pose integrated with the commanded twist), and helpers for poses.
#pragma once

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "core/vision/target_image.hpp"
#include "core/vision/vision_pipeline.hpp"
#include "drivers/sim_camera/giver_motion.hpp"
#include "drivers/sim_camera/sim_objects.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"

namespace handover::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline std::string targetPath(const std::string& id) {
  return std::string(HANDOVER_TARGET_DIR) + "/" + id + ".hvt";
}

// Camera `standoff` m from the object origin, orbited by `angleDeg` about the object-frame
// `axis` (through the origin), then rolled by `rollDeg` about its optical axis.
inline vpHomogeneousMatrix orbitPose(double standoff, double angleDeg, const vpColVector& axis,
                                     double rollDeg = 0.0) {
  const vpHomogeneousMatrix oMcFront = drivers::frontViewPose(standoff).inverse();
  const vpColVector n = axis / axis.frobeniusNorm();
  const vpThetaUVector tu(angleDeg * kDeg * n[0], angleDeg * kDeg * n[1], angleDeg * kDeg * n[2]);
  const vpHomogeneousMatrix orbit(vpTranslationVector(0, 0, 0), vpRotationMatrix(tu));
  const vpHomogeneousMatrix roll(vpTranslationVector(0, 0, 0),
                                 vpRotationMatrix(vpThetaUVector(0, 0, rollDeg * kDeg)));
  return (orbit * oMcFront * roll).inverse();  // cMo
}

inline double translationError(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  return (a.getTranslationVector() - b.getTranslationVector()).frobeniusNorm();
}

inline double rotationErrorDeg(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  const vpThetaUVector tu((a.getRotationMatrix().t() * b.getRotationMatrix()));
  return std::sqrt(tu.sumSquare()) / kDeg;
}

struct LoopResult {
  std::vector<double> time;
  std::vector<double> errorNorm;
  std::vector<core::VisionOutput> outputs;
  vpHomogeneousMatrix finalCMo;
  double positionError = 0.0;  // ‖t(cMo) − t(cMo*)‖ at the end, m
  double rotationError = 0.0;  // deg
  // The pipeline reported graspReached (t ≥ t_f and ‖e‖ < ε_v) on some frame: what fires H2R
  // Init → Grasp. ‖e‖ is measured, so near ε_v it flickers; the first frame is what counts.
  bool reached = false;
  double reachedAt = -1.0;  // s, that frame's time
};

struct LoopSettings {
  double duration = 8.0;            // s: t_f plus the λ = 1 exponential decay of the lag
  double dt = 1.0 / 15.0;           // camera frame period (15 Hz keeps the ASan test set fast)
  double trajectoryDuration = 2.0;  // t_f
};

// The giver holds the object at wMo(t); the robot's camera starts at cMo(0) = startCMo and
// moves with the commanded twist (kinematic, camera frame).
inline LoopResult runClosedLoop(drivers::SimRgbdCamera& camera, const core::TargetImage& target,
                                const vpHomogeneousMatrix& graspPose,
                                const vpHomogeneousMatrix& startCMo,
                                const drivers::GiverMotion& giver, const LoopSettings& s) {
  core::VisionPipelineConfig config;
  config.trajectoryDuration = s.trajectoryDuration;
  core::VisionPipeline pipeline(config);
  pipeline.setTarget(target);
  vpHomogeneousMatrix wMc = giver.objectPose(0.0) * startCMo.inverse();
  drivers::RgbdFrame frame;
  LoopResult r;
  const int steps = static_cast<int>(std::lround(s.duration / s.dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * s.dt;
    camera.setPoses(wMc, giver.objectPose(t), t);
    camera.grab(frame);
    const core::VisionOutput& out = pipeline.processFrame(frame, t);
    r.time.push_back(t);
    r.errorNorm.push_back(out.errorNorm);
    r.outputs.push_back(out);
    vpColVector v(6);
    for (unsigned int i = 0; i < 6; ++i) v[i] = out.twist[i];
    wMc = wMc * vpExponentialMap::direct(v, s.dt);  // camera moves with v_c during dt
  }
  r.finalCMo = wMc.inverse() * giver.objectPose(s.duration);
  r.positionError = translationError(r.finalCMo, graspPose);
  r.rotationError = rotationErrorDeg(r.finalCMo, graspPose);
  for (std::size_t k = 0; k < r.outputs.size() && !r.reached; ++k) {
    r.reached = r.outputs[k].graspReached;
    if (r.reached) r.reachedAt = r.time[k];
  }
  return r;
}

}  // namespace handover::test
