// A 40 x 30 x 20 mm gel block (metres) meshed with linear tetrahedra, for the .msh reader test.
// Run: gmsh gel_box.geo -3 -format msh41 -o gel_box.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 0.04, 0.03, 0.02};
Mesh.MeshSizeMax = 0.006;
Mesh.MeshSizeMin = 0.004;
