// A 100 mm bar of two 5 x 50 mm blocks (quartz below biotite) joined by one
// cohesive interface at y = 50 mm: longer than the snap-back length
// 1.2688 E' G / f_t^2 (about 40 mm for the quartz-biotite interface), so
// pulled under displacement control it snaps back after the peak.
//   gmsh -2 -format msh41 snapback_bar.geo -o snapback_bar.msh
W = 5e-3;   // width [m]
H = 50e-3;  // height of a block [m]

Point(1) = {0, 0, 0};  Point(2) = {W, 0, 0};
Point(3) = {W, H, 0};  Point(4) = {0, H, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Point(5) = {0, H, 0};  Point(6) = {W, H, 0};
Point(7) = {W, 2*H, 0}; Point(8) = {0, 2*H, 0};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(2) = {2};

Transfinite Curve {1, 3, 5, 7} = 3;
Transfinite Curve {2, 4, 6, 8} = 11;
Transfinite Surface {1, 2};
Recombine Surface {1, 2};

Physical Surface("Quartz") = {1};
Physical Surface("Biotite") = {2};
Physical Curve("bottom", 1) = {1};
Physical Curve("right", 2) = {2, 6};
Physical Curve("top", 3) = {7};
Physical Curve("left", 4) = {4, 8};
