// GENERATED FILE - DO NOT EDIT. From codegen/model.py by codegen/generate.py.
// Regenerate: cmake --build build --target codegen    Verify: ctest -R codegen_up_to_date
#pragma once

#include <array>
#include <cmath>

namespace iceplan::generated {

// Squared distance to a zone's centre over its squared radius, at one node: >= 1 keeps out of the circle, <= 1 keeps inside it.
struct ZoneAtNode {
  // locals z: [N E]
  // params p: [CN CE inv_r2]
  static constexpr const char* kName = "ZoneAtNode";
  static constexpr int kNumVars = 2;
  static constexpr int kNumParams = 3;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 2;
  static constexpr int kHessNnz = 2;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 1};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalNorth = 0;
  static constexpr int kLocalEast = 1;
  static constexpr int kParamCentreNorth = 0;
  static constexpr int kParamCentreEast = 1;
  static constexpr int kParamInverseRadiusSquared = 2;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void ZoneAtNode::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[2]*(((p[0] - z[0])*(p[0] - z[0])) + ((p[1] - z[1])*(p[1] - z[1])));
}

inline void ZoneAtNode::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*p[2];
  jac_nz[0] = -t0*(p[0] - z[0]);
  jac_nz[1] = -t0*(p[1] - z[1]);
}

inline void ZoneAtNode::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*lambda[0]*p[2];
  hess_nz[0] = t0;
  hess_nz[1] = t0;
}

// ZoneAtNode at a segment's Hermite-Simpson collocation point (the cubic's midpoint), where the path between two nodes comes closest to a circle the nodes straddle.
struct ZoneAtMidpoint {
  // locals z: [N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1]
  // params p: [T wind_N wind_E CN CE inv_r2]
  static constexpr const char* kName = "ZoneAtMidpoint";
  static constexpr int kNumVars = 12;
  static constexpr int kNumParams = 6;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 8;
  static constexpr int kHessNnz = 32;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0, 0, 0, 0, 0, 0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1, 2, 3, 6, 7, 8, 9};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1, 2, 2, 2, 3, 3, 3, 3, 6, 6, 6, 6, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 1, 0, 1, 2, 0, 1, 2, 3, 0, 2, 3, 6, 1, 2, 3, 7, 0, 1, 2, 3, 6, 7, 8, 0, 1, 2, 3, 6, 7, 8, 9};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalNorth0 = 0;
  static constexpr int kLocalEast0 = 1;
  static constexpr int kLocalSpeed0 = 2;
  static constexpr int kLocalHeading0 = 3;
  static constexpr int kLocalAccel0 = 4;
  static constexpr int kLocalBank0 = 5;
  static constexpr int kLocalNorth1 = 6;
  static constexpr int kLocalEast1 = 7;
  static constexpr int kLocalSpeed1 = 8;
  static constexpr int kLocalHeading1 = 9;
  static constexpr int kLocalAccel1 = 10;
  static constexpr int kLocalBank1 = 11;
  static constexpr int kParamSegmentLength = 0;
  static constexpr int kParamWindNorth = 1;
  static constexpr int kParamWindEast = 2;
  static constexpr int kParamCentreNorth = 3;
  static constexpr int kParamCentreEast = 4;
  static constexpr int kParamInverseRadiusSquared = 5;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void ZoneAtMidpoint::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = (1.0/64.0)*p[5]*(((p[0]*(z[2]*std::sin(z[3]) - z[8]*std::sin(z[9])) - 8*p[4] + 4*z[1] + 4*z[7])*(p[0]*(z[2]*std::sin(z[3]) - z[8]*std::sin(z[9])) - 8*p[4] + 4*z[1] + 4*z[7])) + ((p[0]*(z[2]*std::cos(z[3]) - z[8]*std::cos(z[9])) - 8*p[3] + 4*z[0] + 4*z[6])*(p[0]*(z[2]*std::cos(z[3]) - z[8]*std::cos(z[9])) - 8*p[3] + 4*z[0] + 4*z[6])));
}

inline void ZoneAtMidpoint::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = std::cos(z[3]);
  const double t1 = std::cos(z[9]);
  const double t2 = p[0]*(t0*z[2] - t1*z[8]);
  const double t3 = p[5]*(-p[3] + (1.0/8.0)*t2 + (1.0/2.0)*z[0] + (1.0/2.0)*z[6]);
  const double t4 = std::sin(z[3]);
  const double t5 = std::sin(z[9]);
  const double t6 = p[0]*(t4*z[2] - t5*z[8]);
  const double t7 = p[5]*(-p[4] + (1.0/8.0)*t6 + (1.0/2.0)*z[1] + (1.0/2.0)*z[7]);
  const double t8 = -8*p[4] + t6 + 4*z[1] + 4*z[7];
  const double t9 = -8*p[3] + t2 + 4*z[0] + 4*z[6];
  const double t10 = (1.0/32.0)*p[0]*p[5];
  jac_nz[0] = t3;
  jac_nz[1] = t7;
  jac_nz[2] = t10*(t0*t9 + t4*t8);
  jac_nz[3] = t10*z[2]*(t0*t8 - t4*t9);
  jac_nz[4] = t3;
  jac_nz[5] = t7;
  jac_nz[6] = -t10*(t1*t9 + t5*t8);
  jac_nz[7] = -t10*z[8]*(t1*t8 - t5*t9);
}

inline void ZoneAtMidpoint::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = lambda[0]*p[5];
  const double t1 = (1.0/2.0)*t0;
  const double t2 = std::cos(z[3]);
  const double t3 = p[0]*t0;
  const double t4 = (1.0/8.0)*t3;
  const double t5 = t2*t4;
  const double t6 = std::sin(z[3]);
  const double t7 = t4*t6;
  const double t8 = (t6*t6);
  const double t9 = (t2*t2);
  const double t10 = (1.0/32.0)*t0;
  const double t11 = (p[0]*p[0])*t10;
  const double t12 = t6*z[2];
  const double t13 = -t12*t4;
  const double t14 = t2*z[2];
  const double t15 = t14*t4;
  const double t16 = std::sin(z[9]);
  const double t17 = t16*z[8];
  const double t18 = p[0]*(t12 - t17) - 8*p[4] + 4*z[1] + 4*z[7];
  const double t19 = std::cos(z[9]);
  const double t20 = t19*z[8];
  const double t21 = p[0]*(t14 - t20) - 8*p[3] + 4*z[0] + 4*z[6];
  const double t22 = (1.0/32.0)*t3;
  const double t23 = p[0]*z[2];
  const double t24 = -t19*t4;
  const double t25 = -t16*t4;
  const double t26 = t11*(t16*t6 + t19*t2);
  const double t27 = t11*(-t16*t2 + t19*t6);
  const double t28 = (t16*t16);
  const double t29 = (t19*t19);
  const double t30 = t17*t4;
  const double t31 = -t20*t4;
  const double t32 = p[0]*z[8];
  hess_nz[0] = t1;
  hess_nz[1] = t1;
  hess_nz[2] = t5;
  hess_nz[3] = t7;
  hess_nz[4] = t11*(t8 + t9);
  hess_nz[5] = t13;
  hess_nz[6] = t15;
  hess_nz[7] = t22*(t18*t2 - t21*t6);
  hess_nz[8] = t10*t23*(-t18*t6 - t2*t21 + t23*t8 + t23*t9);
  hess_nz[9] = t1;
  hess_nz[10] = t5;
  hess_nz[11] = t13;
  hess_nz[12] = t1;
  hess_nz[13] = t1;
  hess_nz[14] = t7;
  hess_nz[15] = t15;
  hess_nz[16] = t1;
  hess_nz[17] = t24;
  hess_nz[18] = t25;
  hess_nz[19] = -t26;
  hess_nz[20] = t27*z[2];
  hess_nz[21] = t24;
  hess_nz[22] = t25;
  hess_nz[23] = t11*(t28 + t29);
  hess_nz[24] = t30;
  hess_nz[25] = t31;
  hess_nz[26] = -t27*z[8];
  hess_nz[27] = -t26*z[2]*z[8];
  hess_nz[28] = t30;
  hess_nz[29] = t31;
  hess_nz[30] = -t22*(-t16*t21 + t18*t19);
  hess_nz[31] = t10*t32*(t16*t18 + t19*t21 + t28*t32 + t29*t32);
}

}  // namespace iceplan::generated
