#pragma once
// A small slice file (docs/formats.md#slice), shared by the slice reader's tests and the
// map's: the corner of the paper's slice around x = 4/3, at depth 2..4.
namespace skateproof::test {

inline constexpr const char* kSlice = R"([slice]
x = "eps3/eps1"
x_range = [1.0, 3.0]
y = "eps4/eps2"
y_range = [0.0, 0.25]
eps1 = 0.15
eps2 = 2.0
mu = [0, 1]
sign_switch = true
eta_bar = [-1.0, 1.0]
[refine]
initial_depth = 2
max_depth = 4
max_boxes = 5000
)";

}  // namespace skateproof::test
