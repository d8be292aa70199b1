// MuJoCo's planar n-link arm, for `cargo xtask bench-anchors`: the same links as the
// project's criterion benchmark (crates/power-assist/benches/arm.rs), hinges about z, gravity
// along -y, no geometry (so no contacts), no joint damping or armature.
//
// usage: mujoco_bench N L M COM I G q1..qN qd1..qdN qdd1..qddN tau1..tauN
// prints: "inverse" and N torques (mj_inverse at q, qd, qdd); "forward" and N accelerations
// (mj_forward at q, qd with tau applied); then "ns_forward X" and "ns_inverse Y", the best
// over 7 rounds of the mean time per call.
#include <mujoco/mujoco.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return 1e9 * (double)t.tv_sec + (double)t.tv_nsec;
}

int main(int argc, char **argv) {
  if (argc < 7) return 2;
  const int n = atoi(argv[1]);
  const double len = atof(argv[2]), mass = atof(argv[3]), com = atof(argv[4]),
               inertia = atof(argv[5]), g = atof(argv[6]);
  if (n < 1 || n > 6 || argc != 7 + 4 * n) return 2;
  char xml[8192], body[512];
  snprintf(xml, sizeof xml,
           "<mujoco><option gravity='0 %.17g 0' integrator='Euler'>"
           "<flag contact='disable' constraint='disable'/></option><worldbody>",
           -g);
  for (int i = 0; i < n; ++i) {
    snprintf(body, sizeof body,
             "<body pos='%.17g 0 0'><joint type='hinge' axis='0 0 1'/>"
             "<inertial pos='%.17g 0 0' mass='%.17g' diaginertia='%.17g %.17g %.17g'/>",
             i == 0 ? 0.0 : len, com, mass, inertia, inertia, inertia);
    strcat(xml, body);
  }
  for (int i = 0; i < n; ++i) strcat(xml, "</body>");
  strcat(xml, "</worldbody></mujoco>");
  char err[1000] = "";
  mjSpec *spec = mj_parseXMLString(xml, NULL, err, sizeof err);
  if (!spec) {
    fprintf(stderr, "mujoco: %s\n", err);
    return 1;
  }
  mjModel *m = mj_compile(spec, NULL);
  if (!m) {
    fprintf(stderr, "mujoco: compile failed\n");
    return 1;
  }
  mjData *d = mj_makeData(m);
  double qdd[6], tau[6];
  for (int i = 0; i < n; ++i) {
    d->qpos[i] = atof(argv[7 + i]);
    d->qvel[i] = atof(argv[7 + n + i]);
    qdd[i] = atof(argv[7 + 2 * n + i]);
    tau[i] = atof(argv[7 + 3 * n + i]);
  }
  memcpy(d->qacc, qdd, sizeof(double) * n);
  mj_inverse(m, d);
  printf("inverse");
  for (int i = 0; i < n; ++i) printf(" %.17g", d->qfrc_inverse[i]);
  memcpy(d->qfrc_applied, tau, sizeof(double) * n);
  mj_forward(m, d);
  printf("\nforward");
  for (int i = 0; i < n; ++i) printf(" %.17g", d->qacc[i]);
  const int calls = 200000;
  double best_forward = 1e300, best_inverse = 1e300, sink = 0.0;
  for (int round = 0; round < 7; ++round) {
    double t0 = now_ns();
    for (int i = 0; i < calls; ++i) {
      mj_forward(m, d);
      sink += d->qacc[0];
    }
    double ns = (now_ns() - t0) / calls;
    if (ns < best_forward) best_forward = ns;
  }
  for (int round = 0; round < 7; ++round) {
    double t0 = now_ns();
    for (int i = 0; i < calls; ++i) {
      memcpy(d->qacc, qdd, sizeof(double) * n);
      mj_inverse(m, d);
      sink += d->qfrc_inverse[0];
    }
    double ns = (now_ns() - t0) / calls;
    if (ns < best_inverse) best_inverse = ns;
  }
  printf("\nns_forward %.2f\nns_inverse %.2f\nsink %g\n", best_forward, best_inverse, sink);
  mj_deleteData(d);
  mj_deleteModel(m);
  mj_deleteSpec(spec);
  return 0;
}
