// GENERATED FILE - DO NOT EDIT. From codegen/model.py by codegen/generate.py.
// Regenerate: cmake --build build --target codegen    Verify: ctest -R codegen_up_to_date
#pragma once

#include <array>
#include <cmath>

namespace iceplan::generated {

// Squared distance between two UAVs over the squared separation, at one node: >= 1 keeps them apart.
struct SeparationAtNode {
  // locals z: [N E N_u1 E_u1]
  // params p: [inv_r2]
  static constexpr const char* kName = "SeparationAtNode";
  static constexpr int kNumVars = 4;
  static constexpr int kNumParams = 1;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 4;
  static constexpr int kHessNnz = 6;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0, 0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1, 2, 3};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1, 2, 2, 3, 3};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 1, 0, 2, 1, 3};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalNorth = 0;
  static constexpr int kLocalEast = 1;
  static constexpr int kLocalNorthUav1 = 2;
  static constexpr int kLocalEastUav1 = 3;
  static constexpr int kParamInverseRadiusSquared = 0;
  static constexpr int kNumUavs = 2;
  static constexpr int kUavStride = 2;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void SeparationAtNode::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[0]*(((z[0] - z[2])*(z[0] - z[2])) + ((z[1] - z[3])*(z[1] - z[3])));
}

inline void SeparationAtNode::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*p[0];
  const double t1 = t0*(z[0] - z[2]);
  const double t2 = t0*(z[1] - z[3]);
  jac_nz[0] = t1;
  jac_nz[1] = t2;
  jac_nz[2] = -t1;
  jac_nz[3] = -t2;
}

inline void SeparationAtNode::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*lambda[0]*p[0];
  const double t1 = -t0;
  hess_nz[0] = t0;
  hess_nz[1] = t0;
  hess_nz[2] = t1;
  hess_nz[3] = t0;
  hess_nz[4] = t1;
  hess_nz[5] = t0;
}

// SeparationAtNode at a segment's collocation point, each UAV at its own Hermite-Simpson midpoint. Locals: each UAV's 12 segment locals in UavDefect's order (the second's from kUavStride).
struct SeparationAtMidpoint {
  // locals z: [N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1 N0_u1 E0_u1 V0_u1 psi0_u1 a0_u1 phi0_u1 N1_u1 E1_u1 V1_u1 psi1_u1 a1_u1 phi1_u1]
  // params p: [T wind_N wind_E inv_r2]
  static constexpr const char* kName = "SeparationAtMidpoint";
  static constexpr int kNumVars = 24;
  static constexpr int kNumParams = 4;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 16;
  static constexpr int kHessNnz = 120;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 15, 18, 19, 20, 21};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1, 2, 2, 2, 3, 3, 3, 3, 6, 6, 6, 6, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 12, 12, 12, 12, 12, 12, 12, 13, 13, 13, 13, 13, 13, 13, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 18, 18, 18, 18, 18, 18, 18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 1, 0, 1, 2, 0, 1, 2, 3, 0, 2, 3, 6, 1, 2, 3, 7, 0, 1, 2, 3, 6, 7, 8, 0, 1, 2, 3, 6, 7, 8, 9, 0, 2, 3, 6, 8, 9, 12, 1, 2, 3, 7, 8, 9, 13, 0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 15, 0, 2, 3, 6, 8, 9, 12, 14, 15, 18, 1, 2, 3, 7, 8, 9, 13, 14, 15, 19, 0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 15, 18, 19, 20, 0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 15, 18, 19, 20, 21};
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
  static constexpr int kLocalNorth0Uav1 = 12;
  static constexpr int kLocalEast0Uav1 = 13;
  static constexpr int kLocalSpeed0Uav1 = 14;
  static constexpr int kLocalHeading0Uav1 = 15;
  static constexpr int kLocalAccel0Uav1 = 16;
  static constexpr int kLocalBank0Uav1 = 17;
  static constexpr int kLocalNorth1Uav1 = 18;
  static constexpr int kLocalEast1Uav1 = 19;
  static constexpr int kLocalSpeed1Uav1 = 20;
  static constexpr int kLocalHeading1Uav1 = 21;
  static constexpr int kLocalAccel1Uav1 = 22;
  static constexpr int kLocalBank1Uav1 = 23;
  static constexpr int kParamSegmentLength = 0;
  static constexpr int kParamWindNorth = 1;
  static constexpr int kParamWindEast = 2;
  static constexpr int kParamInverseRadiusSquared = 3;
  static constexpr int kNumUavs = 2;
  static constexpr int kUavStride = 12;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void SeparationAtMidpoint::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = (1.0/64.0)*p[3]*(((p[0]*(z[14]*std::sin(z[15]) - z[20]*std::sin(z[21])) - p[0]*(z[2]*std::sin(z[3]) - z[8]*std::sin(z[9])) + 4*z[13] + 4*z[19] - 4*z[1] - 4*z[7])*(p[0]*(z[14]*std::sin(z[15]) - z[20]*std::sin(z[21])) - p[0]*(z[2]*std::sin(z[3]) - z[8]*std::sin(z[9])) + 4*z[13] + 4*z[19] - 4*z[1] - 4*z[7])) + ((p[0]*(z[14]*std::cos(z[15]) - z[20]*std::cos(z[21])) - p[0]*(z[2]*std::cos(z[3]) - z[8]*std::cos(z[9])) - 4*z[0] + 4*z[12] + 4*z[18] - 4*z[6])*(p[0]*(z[14]*std::cos(z[15]) - z[20]*std::cos(z[21])) - p[0]*(z[2]*std::cos(z[3]) - z[8]*std::cos(z[9])) - 4*z[0] + 4*z[12] + 4*z[18] - 4*z[6])));
}

inline void SeparationAtMidpoint::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = std::cos(z[15]);
  const double t1 = std::cos(z[21]);
  const double t2 = std::cos(z[3]);
  const double t3 = std::cos(z[9]);
  const double t4 = p[0]*(t0*z[14] - t1*z[20]) - p[0]*(t2*z[2] - t3*z[8]) - 4*z[0] + 4*z[12] + 4*z[18] - 4*z[6];
  const double t5 = (1.0/8.0)*p[3];
  const double t6 = t4*t5;
  const double t7 = -t6;
  const double t8 = std::sin(z[15]);
  const double t9 = std::sin(z[21]);
  const double t10 = std::sin(z[3]);
  const double t11 = std::sin(z[9]);
  const double t12 = -p[0]*(t10*z[2] - t11*z[8]) + p[0]*(t8*z[14] - t9*z[20]) + 4*z[13] + 4*z[19] - 4*z[1] - 4*z[7];
  const double t13 = t12*t5;
  const double t14 = -t13;
  const double t15 = (1.0/32.0)*p[0]*p[3];
  jac_nz[0] = t7;
  jac_nz[1] = t14;
  jac_nz[2] = -t15*(t10*t12 + t2*t4);
  jac_nz[3] = -t15*z[2]*(-t10*t4 + t12*t2);
  jac_nz[4] = t7;
  jac_nz[5] = t14;
  jac_nz[6] = t15*(t11*t12 + t3*t4);
  jac_nz[7] = -t15*z[8]*(t11*t4 - t12*t3);
  jac_nz[8] = t6;
  jac_nz[9] = t13;
  jac_nz[10] = t15*(t0*t4 + t12*t8);
  jac_nz[11] = -t15*z[14]*(-t0*t12 + t4*t8);
  jac_nz[12] = t6;
  jac_nz[13] = t13;
  jac_nz[14] = -t15*(t1*t4 + t12*t9);
  jac_nz[15] = -t15*z[20]*(t1*t12 - t4*t9);
}

inline void SeparationAtMidpoint::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = lambda[0]*p[3];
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
  const double t13 = t12*t4;
  const double t14 = -t13;
  const double t15 = t2*z[2];
  const double t16 = t15*t4;
  const double t17 = std::sin(z[15]);
  const double t18 = t17*z[14];
  const double t19 = std::sin(z[21]);
  const double t20 = t19*z[20];
  const double t21 = std::sin(z[9]);
  const double t22 = t21*z[8];
  const double t23 = -p[0]*(t12 - t22) + p[0]*(t18 - t20) + 4*z[13] + 4*z[19] - 4*z[1] - 4*z[7];
  const double t24 = std::cos(z[15]);
  const double t25 = t24*z[14];
  const double t26 = std::cos(z[21]);
  const double t27 = t26*z[20];
  const double t28 = std::cos(z[9]);
  const double t29 = t28*z[8];
  const double t30 = -p[0]*(t15 - t29) + p[0]*(t25 - t27) - 4*z[0] + 4*z[12] + 4*z[18] - 4*z[6];
  const double t31 = (1.0/32.0)*t3;
  const double t32 = p[0]*z[2];
  const double t33 = t28*t4;
  const double t34 = -t33;
  const double t35 = t21*t4;
  const double t36 = -t35;
  const double t37 = t11*(t2*t28 + t21*t6);
  const double t38 = t11*(-t2*t21 + t28*t6);
  const double t39 = (t21*t21);
  const double t40 = (t28*t28);
  const double t41 = t22*t4;
  const double t42 = t29*t4;
  const double t43 = -t42;
  const double t44 = p[0]*z[8];
  const double t45 = -t1;
  const double t46 = -t5;
  const double t47 = -t41;
  const double t48 = -t7;
  const double t49 = -t16;
  const double t50 = t24*t4;
  const double t51 = -t50;
  const double t52 = t17*t4;
  const double t53 = -t52;
  const double t54 = t11*(t17*t6 + t2*t24);
  const double t55 = t11*(t17*t2 - t24*t6);
  const double t56 = t11*(t17*t21 + t24*t28);
  const double t57 = t11*(t17*t28 - t21*t24);
  const double t58 = (t17*t17);
  const double t59 = (t24*t24);
  const double t60 = t18*t4;
  const double t61 = t25*t4;
  const double t62 = -t61;
  const double t63 = -t60;
  const double t64 = p[0]*z[14];
  const double t65 = t26*t4;
  const double t66 = t19*t4;
  const double t67 = t11*(t19*t6 + t2*t26);
  const double t68 = t11*(t19*t2 - t26*t6);
  const double t69 = t11*(t19*t21 + t26*t28);
  const double t70 = t11*(t19*t28 - t21*t26);
  const double t71 = -t65;
  const double t72 = -t66;
  const double t73 = t11*(t17*t19 + t24*t26);
  const double t74 = t11*(t17*t26 - t19*t24);
  const double t75 = (t19*t19);
  const double t76 = (t26*t26);
  const double t77 = t20*t4;
  const double t78 = -t77;
  const double t79 = t27*t4;
  const double t80 = -t79;
  const double t81 = p[0]*z[20];
  hess_nz[0] = t1;
  hess_nz[1] = t1;
  hess_nz[2] = t5;
  hess_nz[3] = t7;
  hess_nz[4] = t11*(t8 + t9);
  hess_nz[5] = t14;
  hess_nz[6] = t16;
  hess_nz[7] = -t31*(t2*t23 - t30*t6);
  hess_nz[8] = t10*t32*(t2*t30 + t23*t6 + t32*t8 + t32*t9);
  hess_nz[9] = t1;
  hess_nz[10] = t5;
  hess_nz[11] = t14;
  hess_nz[12] = t1;
  hess_nz[13] = t1;
  hess_nz[14] = t7;
  hess_nz[15] = t16;
  hess_nz[16] = t1;
  hess_nz[17] = t34;
  hess_nz[18] = t36;
  hess_nz[19] = -t37;
  hess_nz[20] = t38*z[2];
  hess_nz[21] = t34;
  hess_nz[22] = t36;
  hess_nz[23] = t11*(t39 + t40);
  hess_nz[24] = t41;
  hess_nz[25] = t43;
  hess_nz[26] = -t38*z[8];
  hess_nz[27] = -t37*z[2]*z[8];
  hess_nz[28] = t41;
  hess_nz[29] = t43;
  hess_nz[30] = t31*(-t21*t30 + t23*t28);
  hess_nz[31] = t10*t44*(-t21*t23 - t28*t30 + t39*t44 + t40*t44);
  hess_nz[32] = t45;
  hess_nz[33] = t46;
  hess_nz[34] = t13;
  hess_nz[35] = t45;
  hess_nz[36] = t33;
  hess_nz[37] = t47;
  hess_nz[38] = t1;
  hess_nz[39] = t45;
  hess_nz[40] = t48;
  hess_nz[41] = t49;
  hess_nz[42] = t45;
  hess_nz[43] = t35;
  hess_nz[44] = t42;
  hess_nz[45] = t1;
  hess_nz[46] = t51;
  hess_nz[47] = t53;
  hess_nz[48] = -t54;
  hess_nz[49] = -t55*z[2];
  hess_nz[50] = t51;
  hess_nz[51] = t53;
  hess_nz[52] = t56;
  hess_nz[53] = t57*z[8];
  hess_nz[54] = t50;
  hess_nz[55] = t52;
  hess_nz[56] = t11*(t58 + t59);
  hess_nz[57] = t60;
  hess_nz[58] = t62;
  hess_nz[59] = t55*z[14];
  hess_nz[60] = -t54*z[14]*z[2];
  hess_nz[61] = t60;
  hess_nz[62] = t62;
  hess_nz[63] = -t57*z[14];
  hess_nz[64] = t56*z[14]*z[8];
  hess_nz[65] = t63;
  hess_nz[66] = t61;
  hess_nz[67] = t31*(-t17*t30 + t23*t24);
  hess_nz[68] = t10*t64*(-t17*t23 - t24*t30 + t58*t64 + t59*t64);
  hess_nz[69] = t45;
  hess_nz[70] = t46;
  hess_nz[71] = t13;
  hess_nz[72] = t45;
  hess_nz[73] = t33;
  hess_nz[74] = t47;
  hess_nz[75] = t1;
  hess_nz[76] = t50;
  hess_nz[77] = t63;
  hess_nz[78] = t1;
  hess_nz[79] = t45;
  hess_nz[80] = t48;
  hess_nz[81] = t49;
  hess_nz[82] = t45;
  hess_nz[83] = t35;
  hess_nz[84] = t42;
  hess_nz[85] = t1;
  hess_nz[86] = t52;
  hess_nz[87] = t61;
  hess_nz[88] = t1;
  hess_nz[89] = t65;
  hess_nz[90] = t66;
  hess_nz[91] = t67;
  hess_nz[92] = t68*z[2];
  hess_nz[93] = t65;
  hess_nz[94] = t66;
  hess_nz[95] = -t69;
  hess_nz[96] = -t70*z[8];
  hess_nz[97] = t71;
  hess_nz[98] = t72;
  hess_nz[99] = -t73;
  hess_nz[100] = t74*z[14];
  hess_nz[101] = t71;
  hess_nz[102] = t72;
  hess_nz[103] = t11*(t75 + t76);
  hess_nz[104] = t78;
  hess_nz[105] = t79;
  hess_nz[106] = -t68*z[20];
  hess_nz[107] = t67*z[20]*z[2];
  hess_nz[108] = t78;
  hess_nz[109] = t79;
  hess_nz[110] = t70*z[20];
  hess_nz[111] = -t69*z[20]*z[8];
  hess_nz[112] = t77;
  hess_nz[113] = t80;
  hess_nz[114] = -t74*z[20];
  hess_nz[115] = -t73*z[14]*z[20];
  hess_nz[116] = t77;
  hess_nz[117] = t80;
  hess_nz[118] = -t31*(-t19*t30 + t23*t26);
  hess_nz[119] = t10*t81*(t19*t23 + t26*t30 + t75*t81 + t76*t81);
}

}  // namespace iceplan::generated
