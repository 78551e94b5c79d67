// A user mesh in grainczm's convention (meshes/README.md): two bodies, a
// quartz block below a biotite block, joined by one cohesive interface along
// y = 10 mm. Each body has its own points and lines on the interface, so the
// mesh has duplicated nodes there; transfinite lines give both sides the same
// node positions.
//   gmsh -2 -format msh41 two_blocks.geo -o two_blocks.msh
h = 1e-3;   // element size [m]
L = 10e-3;  // block size [m]

// Lower block (quartz)
Point(1) = {0, 0, 0, h};   Point(2) = {L, 0, 0, h};
Point(3) = {L, L, 0, h};   Point(4) = {0, L, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

// Upper block (biotite): its own copy of the interface points and line
Point(5) = {0, L, 0, h};   Point(6) = {L, L, 0, h};
Point(7) = {L, 2*L, 0, h}; Point(8) = {0, 2*L, 0, h};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(2) = {2};

Transfinite Curve {1, 2, 3, 4, 5, 6, 7, 8} = 11;
Transfinite Surface {1, 2};
Recombine Surface {1, 2};

Physical Surface("Quartz") = {1};
Physical Surface("Biotite") = {2};
Physical Curve("bottom", 1) = {1};
Physical Curve("right", 2) = {2, 6};
Physical Curve("top", 3) = {7};
Physical Curve("left", 4) = {4, 8};
