# Print an optspec for argparse to handle cmd's options that are independent of any subcommand.
function __fish_pymesh_global_optspecs
    string join \n q/quiet v/verbose j/threads= h/help V/version
end

function __fish_pymesh_needs_command
    # Figure out if the current invocation already has a command.
    set -l cmd (commandline -opc)
    set -e cmd[1]
    argparse -s (__fish_pymesh_global_optspecs) -- $cmd 2>/dev/null
    or return
    if set -q argv[1]
        # Also print the command, so this can be used to figure out what it is.
        echo $argv[1]
        return 1
    end
    return 0
end

function __fish_pymesh_using_subcommand
    set -l cmd (__fish_pymesh_needs_command)
    test -z "$cmd"
    and return 1
    contains -- $cmd[1] $argv
end

complete -c pymesh -n "__fish_pymesh_needs_command" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_needs_command" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_needs_command" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_needs_command" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_needs_command" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "generate" -d 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "info" -d 'Print PyMesh\'s meshstat report of each mesh as JSON'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "check" -d 'Check mesh properties; exit 0 when all hold, 1 when one fails'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "convert" -d 'Convert between formats, keeping attributes where the output format can hold them'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "attribute" -d 'Add, convert, import, rename and remove attributes; --list the predefined ones'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "highlight" -d 'Mark what is wrong with a mesh as per-element attributes (PyMesh\'s highlight_*.py)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-nan" -d 'Replace NaN/infinite vertex coordinates by their neighbours\' mean'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-isolated-vertices" -d 'Remove vertices no face or voxel uses'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-duplicated-vertices" -d 'Merge vertices at the same place (or within --tol), keeping the most important'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-duplicated-faces" -d 'Remove duplicated faces by PyMesh\'s dominant-orientation rule (or fins only)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "separate" -d 'Split a mesh into its connected components (one file each, or --highlight)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "merge" -d 'Concatenate meshes, recording which input each element came from'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "submesh" -d 'Extract listed faces (or voxels) grown by rings of neighbours'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "tet-boundary" -d 'The boundary surface of a tet or hex mesh'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "transform" -d 'Scale, rotate (about the bounding-box centre) and translate'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "collapse" -d 'Collapse short edges, shortest first, keeping the surface manifold (and features)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "fix" -d 'Repair a scanned or CAD surface: PyMesh\'s fix_mesh.py pipeline'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remesh" -d 'Isotropic remeshing to a target edge length, projected onto the input'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-degenerated-triangles" -d 'Remove exactly degenerate triangles (no new vertices, exact predicates)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "remove-obtuse-triangles" -d 'Split triangles with a corner above a maximum angle'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "split" -d 'Split edges longer than a length until none is left'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "subdivide" -d 'Subdivide triangles 1-to-4, simple or Loop'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "quad-to-tri" -d 'Split quads into triangles'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "hex-to-tet" -d 'Split hexes into tets (6 or 24 per hex)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "tet-to-hex" -d 'Split tets into hexes (4 per tet)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "self-intersections" -d 'List the pairs of faces that intersect (exact; touching at shared elements is not)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "resolve-self-intersection" -d 'Split faces along their intersections so they meet only at vertices and edges'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "boolean" -d 'Union, intersection, difference or symmetric difference of two meshes, exactly'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "csg" -d 'Evaluate a CSG tree of meshes (PyMesh\'s CSGTree JSON) in one arrangement'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "self-union" -d 'Union of a mesh with itself: resolve self-intersections and overlapping shells'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "outer-hull" -d 'The outer hull of a mesh (its outermost layer, or every layer), exactly'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "cells" -d 'Partition space into the cells a mesh\'s faces bound, with winding numbers'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "offset" -d 'Offset a 2D region by a distance (round joins), through the exact 2D engine'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "triangulate" -d 'Mesh a 2D domain (PSLG, points, polylines, a mesh) with Triangle\'s options, exactly'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "retriangulate" -d 'Refine a planar triangle mesh under an area bound (PyMesh\'s retriangulate.py)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "tetrahedralize" -d 'Tetrahedralize a point set: the exact Delaunay tetrahedralization'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "minkowski" -d 'Minkowski sum of a closed mesh with a polyline, exactly'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "hull" -d 'Exact convex hull (2D or 3D) of a mesh\'s vertices or a point set'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "wire" -d 'Wire networks: info, trim, scale, center, symmetry orbits, from-mesh'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "inflate" -d 'Inflate a wire network into a closed triangle mesh (Hart\'s joints and pipes)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "tile" -d 'Tile a wire pattern over a box or a guide mesh; --inflate to get the mesh'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "winding" -d 'Generalised winding numbers of a mesh at query points (fast or --exact)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "distance" -d 'Squared distance, closest face and closest point of a mesh per query point'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "slice" -d 'Planar cross-sections of a mesh as closed polylines'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "diff" -d 'Volume of the symmetric difference of two solids (sampled and exact)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "assemble" -d 'Assemble a FEM matrix (PyMesh\'s Assembler) to Matrix Market, .npz or .dmat'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "solve" -d 'Solve a sparse linear system A X = B (PyMesh\'s SparseSolver)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "geodesic" -d 'Geodesic distance from a vertex by the heat method (PyMesh\'s geodesic.py)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "smooth" -d 'Implicit mean-curvature flow (PyMesh\'s mean_curvature_flow.py)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "completions" -d 'Print a shell completion script (generates completions/)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "man" -d 'Write man pages into a directory (generates man/)'
complete -c pymesh -n "__fish_pymesh_needs_command" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "box" -d 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "icosphere" -d 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "cylinder" -d 'Cylinder, or conical frustum, from p0 to p1'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "tube" -d 'Tube: a frustum with an axial hole'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "tetrahedron" -d 'Regular tetrahedron (one tet and its four faces)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "dodecahedron" -d 'Regular dodecahedron (pentagons fanned into 36 triangles)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and not __fish_seen_subcommand_from box icosphere cylinder tube tetrahedron dodecahedron help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l box-min -d 'Min corner (2 numbers for 2D, 3 for 3D)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l box-max -d 'Max corner' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l num-samples -d 'Cells per axis: one number for all axes, or one per axis' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l subdiv-order -d 'Subdivide each cell into 2^(dim·order) sub-cells first' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l using-simplex -d 'true: triangles/tets; false: quads/hexes' -r -f -a "true\t''
false\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l keep-symmetry -d 'Split cells so the connectivity keeps the box\'s reflective symmetries'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from box" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l radius -d 'Sphere radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l center -d 'Sphere centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l refinement-order -d 'Number of midpoint subdivisions of the icosahedron' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from icosphere" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l p0 -d 'Bottom centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l p1 -d 'Top centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l r0 -d 'Bottom radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l r1 -d 'Top radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l num-segments -d 'Segments of each circle' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from cylinder" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l p0 -d 'Bottom centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l p1 -d 'Top centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l r0-out -d 'Bottom outer radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l r1-out -d 'Top outer radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l r0-in -d 'Bottom inner radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l r1-in -d 'Top inner radius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l num-segments -d 'Segments of each circle' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l with-quad -d 'Quads instead of triangles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tube" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l edge-length -d 'Edge length' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l center -d 'Centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from tetrahedron" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l radius -d 'Circumradius' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l center -d 'Centre' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from dodecahedron" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "box" -d 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "icosphere" -d 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "cylinder" -d 'Cylinder, or conical frustum, from p0 to p1'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "tube" -d 'Tube: a frustum with an axial hole'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "tetrahedron" -d 'Regular tetrahedron (one tet and its four faces)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "dodecahedron" -d 'Regular dodecahedron (pentagons fanned into 36 triangles)'
complete -c pymesh -n "__fish_pymesh_using_subcommand generate; and __fish_seen_subcommand_from help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l require -d 'Exit 1 unless every listed property holds (comma-separated check names, e.g. closed,manifold)' -r -f -a "closed\t'No boundary edges'
manifold\t'Edge- and vertex-manifold'
edge-manifold\t'Every edge has at most two faces'
vertex-manifold\t'Every vertex\'s faces form one fan'
oriented\t'Consistently oriented faces'
single-component\t'One connected component'
no-degenerated-faces\t'No exactly degenerate faces'
no-duplicated-faces\t'No faces with the same vertex set'
no-duplicated-vertices\t'No vertices with equal coordinates'
no-isolated-vertices\t'No unreferenced vertices'
no-inverted-tets\t'No inverted or flat tets'"
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s x -l extended -d 'Add connectivity, duplicates, degeneracies, manifoldness, orientation'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l pretty -d 'Pretty-print the JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l json -d 'Print JSON even when stdout is a terminal (which otherwise gets a table)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l quality -d 'Add `quality`: statistics of the element quality measures (aspect ratio, edge ratio, radius ratios, angles, AMIPS, symmetric Dirichlet) of the faces, or of the tets'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l self-intersection -d 'Add self_intersect, num_self_intersections, num_coplanar_intersecting_faces (exact; 3D triangle meshes, else null)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -l timings -d 'Add read and compute timings (seconds)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand info" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l closed -d 'No boundary edges'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l manifold -d 'Edge- and vertex-manifold'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l edge-manifold -d 'Every edge has at most two faces'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l vertex-manifold -d 'Every vertex\'s faces form a single fan'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l oriented -d 'Consistently oriented faces'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l single-component -d 'One connected component'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l no-degenerated-faces -d 'No exactly degenerate faces'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l no-duplicated-faces -d 'No faces with the same vertex set'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l no-duplicated-vertices -d 'No vertices with equal coordinates'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l no-isolated-vertices -d 'No vertices unused by faces and voxels'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l no-inverted-tets -d 'No inverted or flat tets'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -l json -d 'Print the results as a JSON object instead of lines'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand check" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l drop-zero-dim -d 'Turn a flat 3D mesh (every z exactly 0) into a 2D one, as load_mesh(drop_zero_dim=True)'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand convert" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l add -d 'Predefined attributes to compute (comma-separated, repeatable; see --list)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l convert -d 'Attribute to move to another element kind (stored, or predefined and computed)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l to -d 'The element kind --convert moves to' -r -f -a "vertex\t'One row per vertex'
face\t'One row per face'
voxel\t'One row per voxel (tet or hex)'"
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l as -d 'Name of the --convert result (default: NAME with its domain prefix replaced)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l rename -d 'Rename attribute OLD to NEW (repeatable)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l remove -d 'Remove an attribute (comma-separated, repeatable)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l import -d 'Attribute values from a .dmat, .csv or .txt file: one row per element of --domain' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l formula -d 'Attribute values from a formula evaluated for every element of --domain' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l name -d 'Name of the --import or --formula attribute' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l domain -d 'Element kind of the --import or --formula attribute' -r -f -a "vertex\t'One row per vertex'
face\t'One row per face'
voxel\t'One row per voxel (tet or hex)'"
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l list -d 'Print every predefined attribute: name, domain and meaning'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l json -d 'With --list: print a JSON array instead of lines'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l all -d 'Compute every predefined attribute defined on this mesh'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand attribute" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand highlight" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-nan" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-isolated-vertices" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l tol -d 'Merge distance (0 = identical coordinates only)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l importance -d 'A vertex attribute of the input: within a group, the vertex with the largest value stays' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-vertices" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l fins-only -d 'Remove only pairs of opposite orientation'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-duplicated-faces" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s c -l connectivity -d 'What connects elements' -r -f -a "auto\t'face for a surface, voxel for a volume mesh'
vertex\t'Elements sharing a vertex'
face\t'Faces sharing an edge'
voxel\t'Voxels sharing a face'"
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l highlight -d 'One output with a component_index attribute instead of one file per component'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand separate" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -l maps -d 'Also put the source maps in the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand merge" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l faces -l elements -d 'Elements to keep: comma-separated indices and ranges (a-b, inclusive)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s n -l rings -d 'Rings of neighbours to add' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand submesh" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-boundary" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l scale -d 'One factor, or one per axis (S or SX,SY[,SZ])' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l rotate -d 'AXIS,DEGREES with AXIS x, y, z or three numbers' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l translate -d 'Offset (X,Y[,Z])' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand transform" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l abs-threshold -d 'Absolute length threshold' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l rel-threshold -d 'Threshold as a multiple of the average edge length' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l feature-angle -d 'Dihedral angle in degrees above which an edge is a feature' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l preserve-feature -d 'Keep feature edges and corners'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand collapse" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l detail -d 'Target resolution' -r -f -a "low\t'Target edge length 1% of the bbox diagonal'
normal\t'0.5%'
high\t'0.25%'"
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand fix" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s l -l target-edge-length -d 'Target edge length L' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l iterations -d 'Rounds of split, collapse, flip, smooth, project' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l feature-angle -d 'Dihedral angle in degrees above which an edge is a feature (default: none)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l no-project -d 'Do not project onto the input surface after smoothing'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remesh" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l num-iterations -d 'Rounds of merging and splitting at most' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-degenerated-triangles" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l max-angle -d 'Largest corner angle allowed, in degrees (over 90, under 180)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l max-iterations -d 'Rounds of splitting at most' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand remove-obtuse-triangles" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s l -l max-edge-length -d 'Longest edge allowed' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand split" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l method -d 'Scheme' -r -f -a "simple\t'Midpoints; old vertices stay (PyMesh\'s "simple")'
loop\t'Loop 1987 with crease rules on boundary and non-manifold edges'"
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l order -d 'Number of 1-to-4 steps' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand subdivide" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s s -l keep-symmetry -d 'Four triangles per quad around a new centre vertex'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand quad-to-tri" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l subdiv-order -d 'Split each hex into 8 this many times first' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s s -l keep-symmetry -d '24 tets per hex around face and cell centres'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand hex-to-tet" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand tet-to-hex" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s o -l output -d 'Also write the pairs as an n×2 matrix (.dmat), atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -l timings -d 'Add timings (seconds) to the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-intersections" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand resolve-self-intersection" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l op -d 'The operation' -r -f -a "union\t''
intersection\t''
difference\t''
symmetric-difference\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l engine -d 'Engine (PyMesh\'s names; all 3D ones are the exact arrangement engine)' -r -f -a "auto\t'2D for flat inputs (dim 2, or every z = 0), else 3D'
igl\t''
cgal\t''
corefinement\t''
cork\t''
carve\t''
quick-csg\t''
bsp\t''
clipper\t'The 2D engine (flat inputs)'"
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l fill-rule -d '2D: which winding numbers are inside each operand' -r -f -a "auto\t'Non-zero for meshes (their faces), even-odd for loops of .poly/.wire inputs'
even-odd\t''
non-zero\t''
positive\t''
negative\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -l maps -d 'Also put source and source_face (one entry per face) in the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand boolean" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -l maps -d 'Also put source and source_face in the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand csg" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand self-union" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l engine -d 'Engine name (PyMesh\'s `auto` and `igl` are this exact engine)' -r -f -a "auto\t''
igl\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s R -l all-layers -d 'Peel every layer, one output file each'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand outer-hull" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l cell-meshes -d 'Also write each cell\'s boundary as its own mesh'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -l maps -d 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand cells" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s d -l distance -d 'How far to move the boundary (negative: inwards)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l arc-tolerance -d 'Largest distance between the rounded joins and the true arcs' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l fill-rule -d 'Which winding numbers are inside the input' -r -f -a "auto\t'Non-zero for meshes (their faces), even-odd for loops of .poly/.wire inputs'
even-odd\t''
non-zero\t''
positive\t''
negative\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand offset" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l min-angle -d 'Lower bound on triangle angles, degrees (0: no quality refinement)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l max-area -d 'Maximum triangle area (default: unbounded)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l max-areas -d 'Per-triangle area bounds from this face attribute of an input mesh (<= 0: none)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l holes -d 'Hole seed points, as x y pairs (`--holes 0.5 0.5 2 2`)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l max-steiner -l max-num-steiner-points -d 'Maximum number of Steiner points (default: unbounded)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l algorithm -d 'Triangle\'s Delaunay algorithm (accepted for compatibility)' -r -f -a "divide-and-conquer\t''
sweepline\t''
incremental\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l verbosity -d 'PyMesh\'s verbosity (0-4); the report says what happened, so it only adds -v output' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l voronoi -d 'Also write the Voronoi diagram of the output vertices (.json, .wire or .obj)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l auto-hole-detection -d 'Holes from the winding numbers of the oriented segments (winding 0 = hole)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l keep-convex-hull -d 'Keep every triangle of the convex hull (the hull becomes a boundary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l conforming-delaunay -d 'Conforming Delaunay: split segments until every triangle is Delaunay'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l no-split-boundary -d 'Never split segments on the domain\'s boundary (the angle bound may then fail there)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand triangulate" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s a -l max-area -d 'Largest triangle area' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l tolerance -d 'The sizing tolerance: target edge lengths lie in [0.1·TOL, TOL] (default: the bounding-box diagonal / 20)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l min-angle -d 'Lower bound on triangle angles, degrees (0: no quality refinement)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l boundary-sizing -d 'Grade the triangles by their distance to the boundary (refine_triangulation.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l no-split-boundary -d 'Never split the boundary\'s segments'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l no-steiner-points -d 'Add no Steiner points (only the mesh\'s own vertices are used)'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand retriangulate" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l points -d 'Tetrahedralize the input\'s vertices, ignoring its faces and cells'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand tetrahedralize" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand minkowski" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l engine -d 'PyMesh\'s engine names, accepted for compatibility: every one is pymesh\'s exact hull' -r -f -a "auto\t''
qhull\t''
cgal\t''
triangle\t''
tetgen\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -l maps -d 'Also put source_vertex (one input index per hull vertex) in the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand hull" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "info" -d 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "trim" -d 'Remove dangling edges repeatedly (PyMesh\'s trim), then unused vertices'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "scale" -d 'Scale by one factor or one per axis'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "center" -d 'Translate the bounding-box centre to the origin'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "symmetry" -d 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "from-mesh" -d 'A mesh\'s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and not __fish_seen_subcommand_from info trim scale center symmetry from-mesh help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -l pretty -d 'Pretty-print the JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from info" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from trim" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l factor -d 'One factor, or one per axis' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from scale" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from center" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -l pretty -d 'Pretty-print the JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from symmetry" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s d -l dual -d 'The dual graph: element centroids joined across shared sides'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from from-mesh" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "info" -d 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "trim" -d 'Remove dangling edges repeatedly (PyMesh\'s trim), then unused vertices'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "scale" -d 'Scale by one factor or one per axis'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "center" -d 'Translate the bounding-box centre to the origin'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "symmetry" -d 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "from-mesh" -d 'A mesh\'s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand wire; and __fish_seen_subcommand_from help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s t -l thickness -d 'Uniform thickness (a diameter)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l thickness-file -d 'One thickness per vertex (or per edge with --per-edge): .txt/.csv numbers or .dmat' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l parameters -d 'PyMesh\'s parameters: a modifier or DOF JSON (thickness/offset per symmetry orbit)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l profile -d 'Sides of the regular cross-section polygon (3D networks)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l refine-order -d 'Subdivision steps after inflation' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l refine-method -d 'Subdivision scheme' -r -f -a "simple\t'Midpoint subdivision (PyMesh\'s "simple")'
loop\t'Loop subdivision (smooth)'"
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l pipe-aspect -d 'Pipe segments are about ASPECT × thickness long (PyMesh\'s aspect_max; 0: one segment)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l per-vertex -d '--thickness-file holds one value per vertex (the default)'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l per-edge -d '--thickness-file holds one value per edge'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -l periodic -d 'Inflate a periodic unit cell and clip it to its bounding box'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand inflate" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l bbox -d 'The box: MIN then MAX corner (4 or 6 numbers)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l reps -d 'Cells per axis (with --bbox)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l guide-mesh -d 'A guide mesh: hexes or tets (3D), quads or triangles (2D)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l parameters -d 'PyMesh\'s parameters (modifier or DOF JSON) for the pattern' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l config -d 'A microstructure_gen.py config' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l inflate -d 'Inflate the tiling with this thickness (where no parameter applies)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l profile -d 'Sides of the regular cross-section polygon (3D networks)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l refine-order -d 'Subdivision steps after inflation' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l refine-method -d 'Subdivision scheme' -r -f -a "simple\t'Midpoint subdivision (PyMesh\'s "simple")'
loop\t'Loop subdivision (smooth)'"
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l pipe-aspect -d 'Pipe segments are about ASPECT × thickness long (PyMesh\'s aspect_max; 0: one segment)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s h -l help -d 'Print help (see more with \'--help\')'
complete -c pymesh -n "__fish_pymesh_using_subcommand tile" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l beta -d 'Accuracy of the fast method: nodes nearer than beta × their radius are opened' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l exact -d 'The direct sum over every triangle instead of the fast approximation'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand winding" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l beta -d 'Accuracy of the fast winding numbers that decide the sign' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l signed -d 'Also the signed distance (negative inside, by the winding number)'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand distance" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l direction -d 'Direction orthogonal to the slices (PyMesh\'s --axis)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s N -l n -d 'Number of slices, evenly spaced inside the mesh\'s extent' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l heights -d 'Explicit plane offsets along the unit direction' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand slice" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s n -l num-samples -d 'Sample points in the joint bounding box' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l seed -d 'Seed of the sample sequence' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l beta -d 'Accuracy of the fast winding numbers' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l report -d 'Write the report to PATH instead of stdout' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l no-exact -d 'Skip the exact boolean symmetric difference'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -l timings -d 'Add timings (seconds) to the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand diff" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s o -l output -d 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s f -l format -d 'Output format: mtx, npz, dmat, txt (default: from the extension)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l young -d 'Young\'s modulus E' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l poisson -d 'Poisson\'s ratio (3D: below 0.5; 2D plane stress: below 1)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l density -d 'Mass density' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l timings -d 'Add timings (seconds) to the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -l general -d 'Store symmetric matrices in full ("general") in Matrix Market'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand assemble" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s o -l output -d 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s f -l format -d 'Output format: mtx, npz, dmat, txt (default: from the extension)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l solver -d 'The solver' -r -f -a "LLT\t''
LDLT\t''
LU\t''
QR\t''
CG\t''
LSCG\t''
BiCGSTAB\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l tolerance -d 'Relative residual at which iterative solvers stop' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l max-iterations -d 'Iteration limit of iterative solvers (default: 2 x columns)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l preconditioner -d 'Preconditioner of iterative solvers' -r -f -a "none\t''
jacobi\t''
ic0\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -l timings -d 'Add timings (seconds) to the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand solve" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l source -d 'Source vertex' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l time-factor -d 'Heat time in units of the squared mean edge length (Crane et al.\'s m; 1 = t = h^2)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand geodesic" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l input-format -d 'Input format (default: from the extension; for stdin, sniffed from the content)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s o -l output -d 'Output file, `-` for stdout. Written atomically' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s f -l format -d 'Output format (default: from the output extension; required for stdout)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l quantization -d 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l msh-version -d 'Gmsh version for .msh output: 2.2 (PyMesh\'s) or 4.1' -r -f -a "2.2\t''
4.1\t''"
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l report -d 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)' -r -F
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l time-step -d 'Time step' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l iterations -d 'Number of steps (PyMesh\'s --num-itrs)' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l ascii -d 'Write the text encoding of a format that has a binary one (PLY, STL)'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l float -d 'Write 32-bit floats instead of doubles'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l pretty -d 'Pretty-print the report'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l timings -d 'Add timings (seconds) to the report; off by default so reports are reproducible'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -l use-graph-laplacian -d 'Use the graph Laplacian instead of the cotangent Laplacian'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand smooth" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand completions" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand completions" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand completions" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand completions" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand completions" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand man" -s j -l threads -d 'Worker threads (default: all cores). Output is identical for any value' -r
complete -c pymesh -n "__fish_pymesh_using_subcommand man" -s q -l quiet -d 'Print less (no warnings, no progress, no check summary)'
complete -c pymesh -n "__fish_pymesh_using_subcommand man" -s v -l verbose -d 'Print more about what is done (repeatable)'
complete -c pymesh -n "__fish_pymesh_using_subcommand man" -s h -l help -d 'Print help'
complete -c pymesh -n "__fish_pymesh_using_subcommand man" -s V -l version -d 'Print version'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "generate" -d 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "info" -d 'Print PyMesh\'s meshstat report of each mesh as JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "check" -d 'Check mesh properties; exit 0 when all hold, 1 when one fails'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "convert" -d 'Convert between formats, keeping attributes where the output format can hold them'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "attribute" -d 'Add, convert, import, rename and remove attributes; --list the predefined ones'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "highlight" -d 'Mark what is wrong with a mesh as per-element attributes (PyMesh\'s highlight_*.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-nan" -d 'Replace NaN/infinite vertex coordinates by their neighbours\' mean'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-isolated-vertices" -d 'Remove vertices no face or voxel uses'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-duplicated-vertices" -d 'Merge vertices at the same place (or within --tol), keeping the most important'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-duplicated-faces" -d 'Remove duplicated faces by PyMesh\'s dominant-orientation rule (or fins only)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "separate" -d 'Split a mesh into its connected components (one file each, or --highlight)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "merge" -d 'Concatenate meshes, recording which input each element came from'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "submesh" -d 'Extract listed faces (or voxels) grown by rings of neighbours'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "tet-boundary" -d 'The boundary surface of a tet or hex mesh'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "transform" -d 'Scale, rotate (about the bounding-box centre) and translate'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "collapse" -d 'Collapse short edges, shortest first, keeping the surface manifold (and features)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "fix" -d 'Repair a scanned or CAD surface: PyMesh\'s fix_mesh.py pipeline'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remesh" -d 'Isotropic remeshing to a target edge length, projected onto the input'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-degenerated-triangles" -d 'Remove exactly degenerate triangles (no new vertices, exact predicates)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "remove-obtuse-triangles" -d 'Split triangles with a corner above a maximum angle'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "split" -d 'Split edges longer than a length until none is left'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "subdivide" -d 'Subdivide triangles 1-to-4, simple or Loop'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "quad-to-tri" -d 'Split quads into triangles'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "hex-to-tet" -d 'Split hexes into tets (6 or 24 per hex)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "tet-to-hex" -d 'Split tets into hexes (4 per tet)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "self-intersections" -d 'List the pairs of faces that intersect (exact; touching at shared elements is not)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "resolve-self-intersection" -d 'Split faces along their intersections so they meet only at vertices and edges'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "boolean" -d 'Union, intersection, difference or symmetric difference of two meshes, exactly'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "csg" -d 'Evaluate a CSG tree of meshes (PyMesh\'s CSGTree JSON) in one arrangement'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "self-union" -d 'Union of a mesh with itself: resolve self-intersections and overlapping shells'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "outer-hull" -d 'The outer hull of a mesh (its outermost layer, or every layer), exactly'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "cells" -d 'Partition space into the cells a mesh\'s faces bound, with winding numbers'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "offset" -d 'Offset a 2D region by a distance (round joins), through the exact 2D engine'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "triangulate" -d 'Mesh a 2D domain (PSLG, points, polylines, a mesh) with Triangle\'s options, exactly'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "retriangulate" -d 'Refine a planar triangle mesh under an area bound (PyMesh\'s retriangulate.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "tetrahedralize" -d 'Tetrahedralize a point set: the exact Delaunay tetrahedralization'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "minkowski" -d 'Minkowski sum of a closed mesh with a polyline, exactly'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "hull" -d 'Exact convex hull (2D or 3D) of a mesh\'s vertices or a point set'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "wire" -d 'Wire networks: info, trim, scale, center, symmetry orbits, from-mesh'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "inflate" -d 'Inflate a wire network into a closed triangle mesh (Hart\'s joints and pipes)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "tile" -d 'Tile a wire pattern over a box or a guide mesh; --inflate to get the mesh'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "winding" -d 'Generalised winding numbers of a mesh at query points (fast or --exact)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "distance" -d 'Squared distance, closest face and closest point of a mesh per query point'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "slice" -d 'Planar cross-sections of a mesh as closed polylines'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "diff" -d 'Volume of the symmetric difference of two solids (sampled and exact)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "assemble" -d 'Assemble a FEM matrix (PyMesh\'s Assembler) to Matrix Market, .npz or .dmat'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "solve" -d 'Solve a sparse linear system A X = B (PyMesh\'s SparseSolver)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "geodesic" -d 'Geodesic distance from a vertex by the heat method (PyMesh\'s geodesic.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "smooth" -d 'Implicit mean-curvature flow (PyMesh\'s mean_curvature_flow.py)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "completions" -d 'Print a shell completion script (generates completions/)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "man" -d 'Write man pages into a directory (generates man/)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and not __fish_seen_subcommand_from generate info check convert attribute highlight remove-nan remove-isolated-vertices remove-duplicated-vertices remove-duplicated-faces separate merge submesh tet-boundary transform collapse fix remesh remove-degenerated-triangles remove-obtuse-triangles split subdivide quad-to-tri hex-to-tet tet-to-hex self-intersections resolve-self-intersection boolean csg self-union outer-hull cells offset triangulate retriangulate tetrahedralize minkowski hull wire inflate tile winding distance slice diff assemble solve geodesic smooth completions man help" -f -a "help" -d 'Print this message or the help of the given subcommand(s)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "box" -d 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "icosphere" -d 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "cylinder" -d 'Cylinder, or conical frustum, from p0 to p1'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "tube" -d 'Tube: a frustum with an axial hole'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "tetrahedron" -d 'Regular tetrahedron (one tet and its four faces)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from generate" -f -a "dodecahedron" -d 'Regular dodecahedron (pentagons fanned into 36 triangles)'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "info" -d 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "trim" -d 'Remove dangling edges repeatedly (PyMesh\'s trim), then unused vertices'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "scale" -d 'Scale by one factor or one per axis'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "center" -d 'Translate the bounding-box centre to the origin'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "symmetry" -d 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON'
complete -c pymesh -n "__fish_pymesh_using_subcommand help; and __fish_seen_subcommand_from wire" -f -a "from-mesh" -d 'A mesh\'s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)'
