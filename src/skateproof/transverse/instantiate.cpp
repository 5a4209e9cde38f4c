// Explicit instantiation of every formula of Sec. IV for every supported scalar (STYLE.md,
// after Sophus/Drake): a formula that breaks for one scalar breaks the build.
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/scalars.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof {

#define SKATEPROOF_INSTANTIATE_FORMULAS(T)                                                      \
  template Mat2<T> rot<T>(const T&);                                                            \
  template Mat3<T> rot_bar<T>(const T&);                                                        \
  template Vec3<T> se2_compose<T>(const Vec3<T>&, const Vec3<T>&);                              \
  template Vec3<T> se2_inverse<T>(const Vec3<T>&);                                              \
  template Vec3<T> chained_compose<T>(const Vec3<T>&, const Vec3<T>&);                          \
  template Vec3<T> chained_inverse<T>(const Vec3<T>&);                                          \
  template Vec4<T> f_c<T>(const FcParams<T>&, const T&, const T&);                              \
  template Mat42<T> df_c_dalpha<T>(const FcParams<T>&, const T&, const T&);                     \
  template Vec4<T> Psi<T>(const Vec4<T>&, const T&);                                            \
  template Mat4<T> dPsi_dfc<T>(const Vec4<T>&, const T&);                                       \
  template Vec4<T> dPsi_deta<T>(const Vec4<T>&, const T&);                                      \
  template TransverseValue<T> transverse_value<T>(const FcParams<T>&, const T&, const T&,       \
                                                  const T&);                                    \
  template Vec3<T> h_fn<T>(const HParams<T>&, const T&);                                        \
  template Vec3<T> dh_dbeta<T>(const HParams<T>&, const T&);                                    \
  template T det3<T>(const Mat3<T>&);                                                           \
  template Vec3<T> pose_error<T>(const Vec3<T>&, const Vec3<T>&);                               \
  template Vec3<T> p_g<T>(const Vec3<T>&, const Vec3<T>&);                                      \
  template Vec3<T> z_g<T>(const Vec3<T>&, const Vec3<T>&);                                      \
  template Mat3<T> A_g<T>(const Vec3<T>&);                                                      \
  template Mat3<T> H_g<T>(const T&, const Vec3<T>&, const Mat32<T>&);                           \
  template Mat3<T> H_g_bar<T>(const TransverseValue<T>&);                                       \
  template T det_H_g_bar<T>(const FcParams<T>&, const T&, const T&, const T&);                  \
  template T det_H_g_bar_numerator<T>(const FcParams<T>&, const T&, const T&);                  \
  template T det_H_g_bar_closed<T>(const FcParams<T>&, const T&, const T&, const T&);           \
  template std::array<T, 2> det_H_g_bar_closed_ends<T>(const FcParams<T>&, const T&, const T&,  \
                                                       const T&, const T&, const T&);           \
  template Mat3<T> B_g<T>(const Vec3<T>&, const TransverseValue<T>&);                           \
  template Vec3<T> q_g<T>(const Vec3<T>&, const TransverseValue<T>&, const T&, const Vec3<T>&); \
  template Vec3<T> xi<T>(const Vec3<T>&, const Vec3<T>&);                                       \
  template Vec3<T> p_xi<T>(const Vec3<T>&, const T&, const Vec3<T>&);                           \
  template Vec3<T> z_xi<T>(const Vec3<T>&, const Vec3<T>&);                                     \
  template Mat3<T> A_xi<T>(const Vec3<T>&, const Vec3<T>&);                                     \
  template Mat3<T> H_xi<T>(const Vec3<T>&, const Vec3<T>&);                                     \
  template Mat3<T> B_xi<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&);                     \
  template Vec3<T> q_xi<T>(const Vec3<T>&, const Vec3<T>&);

#define SKATEPROOF_X(T) SKATEPROOF_INSTANTIATE_FORMULAS(T)
SKATEPROOF_FOR_EACH_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof
