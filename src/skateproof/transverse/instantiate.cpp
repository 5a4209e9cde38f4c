// Explicit instantiation of every formula of Sec. IV for every supported scalar (STYLE.md,
// after Sophus/Drake): a formula that breaks for one scalar breaks the build. The headers
// declare the transverse formulas `extern template` for these scalars, so this file is where
// they are compiled; the header-only lie/ formulas are instantiated here only to be checked.
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/scalars.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof::lie {

#define SKATEPROOF_X(T)                                                \
  template Mat2<T> rot<T>(const T&);                                   \
  template Mat3<T> rot_bar<T>(const T&);                               \
  template Vec3<T> se2_compose<T>(const Vec3<T>&, const Vec3<T>&);     \
  template Vec3<T> se2_inverse<T>(const Vec3<T>&);                     \
  template Vec3<T> chained_compose<T>(const Vec3<T>&, const Vec3<T>&); \
  template Vec3<T> chained_inverse<T>(const Vec3<T>&);
SKATEPROOF_FOR_EACH_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof::lie

namespace skateproof::transverse {

#define SKATEPROOF_X(T)                    \
  SKATEPROOF_TRANSVERSE_FORMULAS(, T)      \
  SKATEPROOF_FIRST_SUBSYSTEM_FORMULAS(, T) \
  SKATEPROOF_SECOND_SUBSYSTEM_FORMULAS(, T)
SKATEPROOF_FOR_EACH_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof::transverse
