// GENERATED FILE - DO NOT EDIT. From codegen/model.py by codegen/generate.py.
// Regenerate: cmake --build build --target codegen    Verify: ctest -R codegen_up_to_date
#pragma once

#include <array>
#include <cmath>

namespace iceplan::generated {

// Objective term w ((N - TN)^2 + (E - TE)^2) at one node.
struct QuadraticDistance {
  // locals z: [N E]
  // params p: [TN TE weight]
  static constexpr const char* kName = "QuadraticDistance";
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
  static constexpr int kParamTargetNorth = 0;
  static constexpr int kParamTargetEast = 1;
  static constexpr int kParamWeight = 2;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void QuadraticDistance::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[2]*(((p[0] - z[0])*(p[0] - z[0])) + ((p[1] - z[1])*(p[1] - z[1])));
}

inline void QuadraticDistance::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*p[2];
  jac_nz[0] = -t0*(p[0] - z[0]);
  jac_nz[1] = -t0*(p[1] - z[1]);
}

inline void QuadraticDistance::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*lambda[0]*p[2];
  hess_nz[0] = t0;
  hess_nz[1] = t0;
}

// Objective term w rho at one node, rho smoothed by eps.
struct NormDistance {
  // locals z: [N E]
  // params p: [TN TE eps weight]
  static constexpr const char* kName = "NormDistance";
  static constexpr int kNumVars = 2;
  static constexpr int kNumParams = 4;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 2;
  static constexpr int kHessNnz = 3;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1, 1};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 0, 1};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalNorth = 0;
  static constexpr int kLocalEast = 1;
  static constexpr int kParamTargetNorth = 0;
  static constexpr int kParamTargetEast = 1;
  static constexpr int kParamSmoothing = 2;
  static constexpr int kParamWeight = 3;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void NormDistance::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[3]*std::sqrt((p[2]*p[2]) + ((p[0] - z[0])*(p[0] - z[0])) + ((p[1] - z[1])*(p[1] - z[1])));
}

inline void NormDistance::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = p[0] - z[0];
  const double t1 = p[1] - z[1];
  const double t2 = p[3]/std::sqrt((p[2]*p[2]) + (t0*t0) + (t1*t1));
  jac_nz[0] = -t0*t2;
  jac_nz[1] = -t1*t2;
}

inline void NormDistance::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = p[0] - z[0];
  const double t1 = (t0*t0);
  const double t2 = p[1] - z[1];
  const double t3 = (t2*t2);
  const double t4 = (p[2]*p[2]) + t1 + t3;
  const double t5 = (1.0/(t4));
  const double t6 = lambda[0]*p[3];
  const double t7 = t6/std::sqrt(t4);
  hess_nz[0] = -t7*(t1*t5 - 1);
  hess_nz[1] = -t0*t2*t6/((t4)*std::sqrt(t4));
  hess_nz[2] = -t7*(t3*t5 - 1);
}

// Objective term -w exp(-k rho) at one node.
struct ExponentialDistance {
  // locals z: [N E]
  // params p: [TN TE eps k weight]
  static constexpr const char* kName = "ExponentialDistance";
  static constexpr int kNumVars = 2;
  static constexpr int kNumParams = 5;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 2;
  static constexpr int kHessNnz = 3;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1, 1};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 0, 1};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalNorth = 0;
  static constexpr int kLocalEast = 1;
  static constexpr int kParamTargetNorth = 0;
  static constexpr int kParamTargetEast = 1;
  static constexpr int kParamSmoothing = 2;
  static constexpr int kParamK = 3;
  static constexpr int kParamWeight = 4;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void ExponentialDistance::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = -p[4]*std::exp(-p[3]*std::sqrt((p[2]*p[2]) + ((p[0] - z[0])*(p[0] - z[0])) + ((p[1] - z[1])*(p[1] - z[1]))));
}

inline void ExponentialDistance::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  const double t0 = p[0] - z[0];
  const double t1 = p[1] - z[1];
  const double t2 = std::sqrt((p[2]*p[2]) + (t0*t0) + (t1*t1));
  const double t3 = p[3]*p[4]*std::exp(-p[3]*t2)/t2;
  jac_nz[0] = -t0*t3;
  jac_nz[1] = -t1*t3;
}

inline void ExponentialDistance::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = p[0] - z[0];
  const double t1 = (t0*t0);
  const double t2 = p[1] - z[1];
  const double t3 = (t2*t2);
  const double t4 = (p[2]*p[2]) + t1 + t3;
  const double t5 = std::sqrt(t4);
  const double t6 = -1/t5;
  const double t7 = (1.0/((t4)*std::sqrt(t4)));
  const double t8 = p[3]/t4;
  const double t9 = lambda[0]*p[3]*p[4]*std::exp(-p[3]*t5);
  hess_nz[0] = -t9*(t1*t7 + t1*t8 + t6);
  hess_nz[1] = -t0*t2*t9*(t7 + t8);
  hess_nz[2] = -t9*(t3*t7 + t3*t8 + t6);
}

// Objective term w U of one target at one node.
struct UncertaintyLevel {
  // locals z: [U]
  // params p: [weight]
  static constexpr const char* kName = "UncertaintyLevel";
  static constexpr int kNumVars = 1;
  static constexpr int kNumParams = 1;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 1;
  static constexpr int kHessNnz = 0;
  static constexpr std::array<int, kJacNnz> kJacRow{0};
  static constexpr std::array<int, kJacNnz> kJacCol{0};
  static constexpr std::array<int, kHessNnz> kHessRow{};
  static constexpr std::array<int, kHessNnz> kHessCol{};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalUncertainty = 0;
  static constexpr int kParamWeight = 0;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void UncertaintyLevel::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[0]*z[0];
}

inline void UncertaintyLevel::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  jac_nz[0] = p[0];
}

inline void UncertaintyLevel::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  (void)lambda;
  (void)hess_nz;
}

// Objective term W_a a^2 + W_r phi^2 at one node.
struct InputEffort {
  // locals z: [a phi]
  // params p: [weight_accel weight_bank]
  static constexpr const char* kName = "InputEffort";
  static constexpr int kNumVars = 2;
  static constexpr int kNumParams = 2;
  static constexpr int kNumRows = 1;
  static constexpr int kJacNnz = 2;
  static constexpr int kHessNnz = 2;
  static constexpr std::array<int, kJacNnz> kJacRow{0, 0};
  static constexpr std::array<int, kJacNnz> kJacCol{0, 1};
  static constexpr std::array<int, kHessNnz> kHessRow{0, 1};
  static constexpr std::array<int, kHessNnz> kHessCol{0, 1};
  // Entries by name: z[kLocal...], p[kParam...].
  static constexpr int kLocalAccel = 0;
  static constexpr int kLocalBank = 1;
  static constexpr int kParamWeightAccel = 0;
  static constexpr int kParamWeightBank = 1;
  static void eval(const double* z, const double* p, double* out);
  static void eval_jac(const double* z, const double* p, double* jac_nz);
  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);
};

inline void InputEffort::eval(const double* z, const double* p, double* out) {
  (void)z;
  (void)p;
  out[0] = p[0]*(z[0]*z[0]) + p[1]*(z[1]*z[1]);
}

inline void InputEffort::eval_jac(const double* z, const double* p, double* jac_nz) {
  (void)z;
  (void)p;
  jac_nz[0] = 2*p[0]*z[0];
  jac_nz[1] = 2*p[1]*z[1];
}

inline void InputEffort::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {
  (void)z;
  (void)p;
  const double t0 = 2*lambda[0];
  hess_nz[0] = p[0]*t0;
  hess_nz[1] = p[1]*t0;
}

}  // namespace iceplan::generated
