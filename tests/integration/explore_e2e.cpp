// Diagnostic driver (not a test): prints a scenario run's transitions and a few signals.
#include <cstdio>
#include "scenario_runner_support.hpp"
using namespace handover::app;
int main(int argc, char** argv) {
  auto spec = testing::shippedScenario(argc > 1 ? argv[1] : "h2r_r2h_object_A.json");
  if (argc > 2) spec.duration = atof(argv[2]);
  auto p = testing::defaultParameters();
  auto run = testing::runScenario(spec, p, argc > 3 ? atoi(argv[3]) : 50);
  for (auto& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::Transition)
      printf("%7.3f r%d %s: %s -> %s [%s] %s=%.3f %s=%.3f\n", e.time, e.robot, e.transition.machine,
             e.transition.from, e.transition.to, e.transition.guard,
             e.transition.values[0].name ? e.transition.values[0].name : "",
             e.transition.values[0].value,
             e.transition.values[1].name ? e.transition.values[1].name : "",
             e.transition.values[1].value);
    else
      printf("%7.3f r%d event kind=%d reason=%s\n", e.time, e.robot, (int)e.kind,
             holdReasonName(e.reason));
  }
  for (auto& r : run.records) {
    auto& a = r.robots[0];
    if (((int)(r.time * 10)) % 5 == 0)
      printf(
          "t=%6.2f m=%d st=%d grip=%.2f ref=%.2f fnLS=%.2f ft=%.2f fz=%.2f pull=%.2f w=%.3f "
          "serr=%.4f arm=(%.3f %.3f) obj=(%.3f %.3f %.3f) true=%.2f min=%.2f ghand=%.2f rhand=%.2f "
          "gp=%d rp=%d",
          r.time, a.machine, a.fsmState, a.gripForce, a.gripReference, a.minGripForce,
          a.tangentialForce, a.verticalForce, a.pullForce, a.slipVelocity, a.servoError,
          a.armPosition[0], a.armPosition[2], r.objectPosition[0], r.objectPosition[1],
          r.objectAngle, a.trueGripForce, a.trueMinGripForce, r.giverHandForce, r.receiverHandForce,
          r.giverPhase, r.receiverPhase);
    printf(" fh=%d hold=%d mode=%d width=%.4f ev=%d fresh=%d", a.faultHold, a.holdReason,
           a.gripMode, a.gripperWidth, a.estimateValid, a.sampleFresh);
    if (r.robotCount > 1) {
      auto& b = r.robots[1];
      printf(" | g st=%d grip=%.2f ref=%.2f fnLS=%.2f pull=%.2f wg=%.3f th=%.3f", b.fsmState,
             b.gripForce, b.gripReference, b.minGripForce, b.pullForce, b.virtualSlipVelocity,
             b.virtualAngle);
    }
    printf("\n");
  }
  printf("dropped=%d end=%.2f\n", run.dropped, run.endTime);
}
