// Two grains of one rock (named Lower and Upper, as two minerals of the
// same properties) joined by one straight boundary through the
// centre of a 10 x 20 mm specimen, inclined at theta (degrees) to the load
// axis (y), for the Coulomb check of a single boundary (issue 23,
// check_coulomb.sh). Both grains have their own points and lines on the
// boundary; transfinite lines give both sides the same nodes.
//   gmsh -2 -format msh41 -setnumber theta 30 inclined_boundary.geo -o inclined_30.msh
If (!Exists(theta))
  theta = 45;
EndIf
W = 10e-3; H = 20e-3;
slope = 1 / Tan(theta * Pi / 180);    // dy/dx of the boundary
yl = H / 2 - slope * W / 2;           // where it meets the left side
yr = H / 2 + slope * W / 2;           // and the right side
n_across = 11; n_low = 11; n_high = 11;

// Lower grain
Point(1) = {0, 0, 0};  Point(2) = {W, 0, 0};
Point(3) = {W, yr, 0}; Point(4) = {0, yl, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

// Upper grain: its own copy of the boundary
Point(5) = {0, yl, 0}; Point(6) = {W, yr, 0};
Point(7) = {W, H, 0};  Point(8) = {0, H, 0};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(2) = {2};

Transfinite Curve {1, 3, 5, 7} = n_across;
Transfinite Curve {2, 4, 6, 8} = 16;
Transfinite Surface {1, 2};
Recombine Surface {1, 2};

Physical Surface("Lower") = {1};
Physical Surface("Upper") = {2};
Physical Curve("bottom", 1) = {1};
Physical Curve("right", 2) = {2, 6};
Physical Curve("top", 3) = {7};
Physical Curve("left", 4) = {4, 8};
