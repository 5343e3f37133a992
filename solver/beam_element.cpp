// solver/beam_element.cpp — internal force and analytic tangent of the helicoidal SE(3) beam element.
#include "solver/beam_element.hpp"

#include "solver/lie/se3.hpp"

namespace rf::solver {

void compute_beam_element(const SE3& X_WA, const SE3& X_WB, double L, const Vec6& strain0, const Mat6& C,
                          bool want_tangent, BeamElementOutput& out) {
  const Vec6 d = lie::log_se3(X_WA.inverse() * X_WB);
  out.relative_angle = d.tail<3>().norm();
  out.strain = d / L - strain0;
  out.stress = C * out.strain;
  // Variation: dd = P [dh_A; dh_B] with P = [-Jr^-1(-d), Jr^-1(d)], so g = P^T sigma and
  // K = P^T (C/L) P + [D(-d); D(d)] P, D(y) = d(Jr^-T(y) sigma)/dy at fixed sigma.
  // One evaluation serves both ends: Jr^-1(-d) = Jr^-1(d) - ad(d) (the odd part of Jr^-1 is ad/2),
  // hence Jr^-T(-d) sigma = Jr^-T(d) sigma - coad(sigma) d and D(-d) = coad(sigma) - D(d).
  if (!want_tangent) {
    const Vec6 gB = lie::Jr_inv_se3_transpose_times(d, out.stress);
    out.g.head<6>() = -(gB - lie::coad(out.stress) * d);
    out.g.tail<6>() = gB;
    return;
  }
  const lie::JrInvWithDerivative JB = lie::Jr_inv_se3_with_derivative(d, out.stress);
  const Mat6 adD = lie::ad(d);
  const Mat6 cosig = lie::coad(out.stress);
  const Mat6 Ja = JB.Jr_inv - adD;  // Jr^-1(-d)
  out.g.head<6>() = -(JB.JrinvT_s - cosig * d);
  out.g.tail<6>() = JB.JrinvT_s;
  const Mat6& Jb = JB.Jr_inv;
  const Mat6& Db = JB.dJrinvT_s;
  const Mat6 Da = cosig - Db;
  const Mat6 CL = C / L;
  Mat6 CJa, CJb;
  if ((C - Mat6(C.diagonal().asDiagonal())).isZero(0.0)) {  // the usual section: rows scaled, the same values
    CJa.noalias() = CL.diagonal().asDiagonal() * Ja;
    CJb.noalias() = CL.diagonal().asDiagonal() * Jb;
  } else {
    CJa.noalias() = CL * Ja;
    CJb.noalias() = CL * Jb;
  }
  out.K.topLeftCorner<6, 6>().noalias() = Ja.transpose() * CJa - Da * Ja;
  out.K.topRightCorner<6, 6>().noalias() = Da * Jb - Ja.transpose() * CJb;
  out.K.bottomLeftCorner<6, 6>().noalias() = -(Jb.transpose() * CJa) - Db * Ja;
  out.K.bottomRightCorner<6, 6>().noalias() = Jb.transpose() * CJb + Db * Jb;
}

double beam_element_energy(const SE3& X_WA, const SE3& X_WB, double L, const Vec6& strain0, const Mat6& C) {
  const Vec6 e = lie::log_se3(X_WA.inverse() * X_WB) / L - strain0;
  return 0.5 * L * e.dot(C * e);
}

}  // namespace rf::solver
