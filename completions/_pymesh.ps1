
using namespace System.Management.Automation
using namespace System.Management.Automation.Language

Register-ArgumentCompleter -Native -CommandName 'pymesh' -ScriptBlock {
    param($wordToComplete, $commandAst, $cursorPosition)

    $commandElements = $commandAst.CommandElements
    $command = @(
        'pymesh'
        for ($i = 1; $i -lt $commandElements.Count; $i++) {
            $element = $commandElements[$i]
            if ($element -isnot [StringConstantExpressionAst] -or
                $element.StringConstantType -ne [StringConstantType]::BareWord -or
                $element.Value.StartsWith('-') -or
                $element.Value -eq $wordToComplete) {
                break
        }
        $element.Value
    }) -join ';'

    $completions = @(switch ($command) {
        'pymesh' {
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('generate', 'generate', [CompletionResultType]::ParameterValue, 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)')
            [CompletionResult]::new('info', 'info', [CompletionResultType]::ParameterValue, 'Print PyMesh''s meshstat report of each mesh as JSON')
            [CompletionResult]::new('check', 'check', [CompletionResultType]::ParameterValue, 'Check mesh properties; exit 0 when all hold, 1 when one fails')
            [CompletionResult]::new('convert', 'convert', [CompletionResultType]::ParameterValue, 'Convert between formats, keeping attributes where the output format can hold them')
            [CompletionResult]::new('attribute', 'attribute', [CompletionResultType]::ParameterValue, 'Add, convert, import, rename and remove attributes; --list the predefined ones')
            [CompletionResult]::new('highlight', 'highlight', [CompletionResultType]::ParameterValue, 'Mark what is wrong with a mesh as per-element attributes (PyMesh''s highlight_*.py)')
            [CompletionResult]::new('remove-nan', 'remove-nan', [CompletionResultType]::ParameterValue, 'Replace NaN/infinite vertex coordinates by their neighbours'' mean')
            [CompletionResult]::new('remove-isolated-vertices', 'remove-isolated-vertices', [CompletionResultType]::ParameterValue, 'Remove vertices no face or voxel uses')
            [CompletionResult]::new('remove-duplicated-vertices', 'remove-duplicated-vertices', [CompletionResultType]::ParameterValue, 'Merge vertices at the same place (or within --tol), keeping the most important')
            [CompletionResult]::new('remove-duplicated-faces', 'remove-duplicated-faces', [CompletionResultType]::ParameterValue, 'Remove duplicated faces by PyMesh''s dominant-orientation rule (or fins only)')
            [CompletionResult]::new('separate', 'separate', [CompletionResultType]::ParameterValue, 'Split a mesh into its connected components (one file each, or --highlight)')
            [CompletionResult]::new('merge', 'merge', [CompletionResultType]::ParameterValue, 'Concatenate meshes, recording which input each element came from')
            [CompletionResult]::new('submesh', 'submesh', [CompletionResultType]::ParameterValue, 'Extract listed faces (or voxels) grown by rings of neighbours')
            [CompletionResult]::new('tet-boundary', 'tet-boundary', [CompletionResultType]::ParameterValue, 'The boundary surface of a tet or hex mesh')
            [CompletionResult]::new('transform', 'transform', [CompletionResultType]::ParameterValue, 'Scale, rotate (about the bounding-box centre) and translate')
            [CompletionResult]::new('collapse', 'collapse', [CompletionResultType]::ParameterValue, 'Collapse short edges, shortest first, keeping the surface manifold (and features)')
            [CompletionResult]::new('fix', 'fix', [CompletionResultType]::ParameterValue, 'Repair a scanned or CAD surface: PyMesh''s fix_mesh.py pipeline')
            [CompletionResult]::new('remesh', 'remesh', [CompletionResultType]::ParameterValue, 'Isotropic remeshing to a target edge length, projected onto the input')
            [CompletionResult]::new('remove-degenerated-triangles', 'remove-degenerated-triangles', [CompletionResultType]::ParameterValue, 'Remove exactly degenerate triangles (no new vertices, exact predicates)')
            [CompletionResult]::new('remove-obtuse-triangles', 'remove-obtuse-triangles', [CompletionResultType]::ParameterValue, 'Split triangles with a corner above a maximum angle')
            [CompletionResult]::new('split', 'split', [CompletionResultType]::ParameterValue, 'Split edges longer than a length until none is left')
            [CompletionResult]::new('subdivide', 'subdivide', [CompletionResultType]::ParameterValue, 'Subdivide triangles 1-to-4, simple or Loop')
            [CompletionResult]::new('quad-to-tri', 'quad-to-tri', [CompletionResultType]::ParameterValue, 'Split quads into triangles')
            [CompletionResult]::new('hex-to-tet', 'hex-to-tet', [CompletionResultType]::ParameterValue, 'Split hexes into tets (6 or 24 per hex)')
            [CompletionResult]::new('tet-to-hex', 'tet-to-hex', [CompletionResultType]::ParameterValue, 'Split tets into hexes (4 per tet)')
            [CompletionResult]::new('self-intersections', 'self-intersections', [CompletionResultType]::ParameterValue, 'List the pairs of faces that intersect (exact; touching at shared elements is not)')
            [CompletionResult]::new('resolve-self-intersection', 'resolve-self-intersection', [CompletionResultType]::ParameterValue, 'Split faces along their intersections so they meet only at vertices and edges')
            [CompletionResult]::new('boolean', 'boolean', [CompletionResultType]::ParameterValue, 'Union, intersection, difference or symmetric difference of two meshes, exactly')
            [CompletionResult]::new('csg', 'csg', [CompletionResultType]::ParameterValue, 'Evaluate a CSG tree of meshes (PyMesh''s CSGTree JSON) in one arrangement')
            [CompletionResult]::new('self-union', 'self-union', [CompletionResultType]::ParameterValue, 'Union of a mesh with itself: resolve self-intersections and overlapping shells')
            [CompletionResult]::new('outer-hull', 'outer-hull', [CompletionResultType]::ParameterValue, 'The outer hull of a mesh (its outermost layer, or every layer), exactly')
            [CompletionResult]::new('cells', 'cells', [CompletionResultType]::ParameterValue, 'Partition space into the cells a mesh''s faces bound, with winding numbers')
            [CompletionResult]::new('offset', 'offset', [CompletionResultType]::ParameterValue, 'Offset a 2D region by a distance (round joins), through the exact 2D engine')
            [CompletionResult]::new('triangulate', 'triangulate', [CompletionResultType]::ParameterValue, 'Mesh a 2D domain (PSLG, points, polylines, a mesh) with Triangle''s options, exactly')
            [CompletionResult]::new('retriangulate', 'retriangulate', [CompletionResultType]::ParameterValue, 'Refine a planar triangle mesh under an area bound (PyMesh''s retriangulate.py)')
            [CompletionResult]::new('tetrahedralize', 'tetrahedralize', [CompletionResultType]::ParameterValue, 'Tetrahedralize a point set: the exact Delaunay tetrahedralization')
            [CompletionResult]::new('minkowski', 'minkowski', [CompletionResultType]::ParameterValue, 'Minkowski sum of a closed mesh with a polyline, exactly')
            [CompletionResult]::new('hull', 'hull', [CompletionResultType]::ParameterValue, 'Exact convex hull (2D or 3D) of a mesh''s vertices or a point set')
            [CompletionResult]::new('wire', 'wire', [CompletionResultType]::ParameterValue, 'Wire networks: info, trim, scale, center, symmetry orbits, from-mesh')
            [CompletionResult]::new('inflate', 'inflate', [CompletionResultType]::ParameterValue, 'Inflate a wire network into a closed triangle mesh (Hart''s joints and pipes)')
            [CompletionResult]::new('tile', 'tile', [CompletionResultType]::ParameterValue, 'Tile a wire pattern over a box or a guide mesh; --inflate to get the mesh')
            [CompletionResult]::new('winding', 'winding', [CompletionResultType]::ParameterValue, 'Generalised winding numbers of a mesh at query points (fast or --exact)')
            [CompletionResult]::new('distance', 'distance', [CompletionResultType]::ParameterValue, 'Squared distance, closest face and closest point of a mesh per query point')
            [CompletionResult]::new('slice', 'slice', [CompletionResultType]::ParameterValue, 'Planar cross-sections of a mesh as closed polylines')
            [CompletionResult]::new('diff', 'diff', [CompletionResultType]::ParameterValue, 'Volume of the symmetric difference of two solids (sampled and exact)')
            [CompletionResult]::new('assemble', 'assemble', [CompletionResultType]::ParameterValue, 'Assemble a FEM matrix (PyMesh''s Assembler) to Matrix Market, .npz or .dmat')
            [CompletionResult]::new('solve', 'solve', [CompletionResultType]::ParameterValue, 'Solve a sparse linear system A X = B (PyMesh''s SparseSolver)')
            [CompletionResult]::new('geodesic', 'geodesic', [CompletionResultType]::ParameterValue, 'Geodesic distance from a vertex by the heat method (PyMesh''s geodesic.py)')
            [CompletionResult]::new('smooth', 'smooth', [CompletionResultType]::ParameterValue, 'Implicit mean-curvature flow (PyMesh''s mean_curvature_flow.py)')
            [CompletionResult]::new('completions', 'completions', [CompletionResultType]::ParameterValue, 'Print a shell completion script (generates completions/)')
            [CompletionResult]::new('man', 'man', [CompletionResultType]::ParameterValue, 'Write man pages into a directory (generates man/)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;generate' {
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('box', 'box', [CompletionResultType]::ParameterValue, 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`')
            [CompletionResult]::new('icosphere', 'icosphere', [CompletionResultType]::ParameterValue, 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)')
            [CompletionResult]::new('cylinder', 'cylinder', [CompletionResultType]::ParameterValue, 'Cylinder, or conical frustum, from p0 to p1')
            [CompletionResult]::new('tube', 'tube', [CompletionResultType]::ParameterValue, 'Tube: a frustum with an axial hole')
            [CompletionResult]::new('tetrahedron', 'tetrahedron', [CompletionResultType]::ParameterValue, 'Regular tetrahedron (one tet and its four faces)')
            [CompletionResult]::new('dodecahedron', 'dodecahedron', [CompletionResultType]::ParameterValue, 'Regular dodecahedron (pentagons fanned into 36 triangles)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;generate;box' {
            [CompletionResult]::new('--box-min', '--box-min', [CompletionResultType]::ParameterName, 'Min corner (2 numbers for 2D, 3 for 3D)')
            [CompletionResult]::new('--box-max', '--box-max', [CompletionResultType]::ParameterName, 'Max corner')
            [CompletionResult]::new('--num-samples', '--num-samples', [CompletionResultType]::ParameterName, 'Cells per axis: one number for all axes, or one per axis')
            [CompletionResult]::new('--subdiv-order', '--subdiv-order', [CompletionResultType]::ParameterName, 'Subdivide each cell into 2^(dim·order) sub-cells first')
            [CompletionResult]::new('--using-simplex', '--using-simplex', [CompletionResultType]::ParameterName, 'true: triangles/tets; false: quads/hexes')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--keep-symmetry', '--keep-symmetry', [CompletionResultType]::ParameterName, 'Split cells so the connectivity keeps the box''s reflective symmetries')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;icosphere' {
            [CompletionResult]::new('--radius', '--radius', [CompletionResultType]::ParameterName, 'Sphere radius')
            [CompletionResult]::new('--center', '--center', [CompletionResultType]::ParameterName, 'Sphere centre')
            [CompletionResult]::new('--refinement-order', '--refinement-order', [CompletionResultType]::ParameterName, 'Number of midpoint subdivisions of the icosahedron')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;cylinder' {
            [CompletionResult]::new('--p0', '--p0', [CompletionResultType]::ParameterName, 'Bottom centre')
            [CompletionResult]::new('--p1', '--p1', [CompletionResultType]::ParameterName, 'Top centre')
            [CompletionResult]::new('--r0', '--r0', [CompletionResultType]::ParameterName, 'Bottom radius')
            [CompletionResult]::new('--r1', '--r1', [CompletionResultType]::ParameterName, 'Top radius')
            [CompletionResult]::new('--num-segments', '--num-segments', [CompletionResultType]::ParameterName, 'Segments of each circle')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;tube' {
            [CompletionResult]::new('--p0', '--p0', [CompletionResultType]::ParameterName, 'Bottom centre')
            [CompletionResult]::new('--p1', '--p1', [CompletionResultType]::ParameterName, 'Top centre')
            [CompletionResult]::new('--r0-out', '--r0-out', [CompletionResultType]::ParameterName, 'Bottom outer radius')
            [CompletionResult]::new('--r1-out', '--r1-out', [CompletionResultType]::ParameterName, 'Top outer radius')
            [CompletionResult]::new('--r0-in', '--r0-in', [CompletionResultType]::ParameterName, 'Bottom inner radius')
            [CompletionResult]::new('--r1-in', '--r1-in', [CompletionResultType]::ParameterName, 'Top inner radius')
            [CompletionResult]::new('--num-segments', '--num-segments', [CompletionResultType]::ParameterName, 'Segments of each circle')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--with-quad', '--with-quad', [CompletionResultType]::ParameterName, 'Quads instead of triangles')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;tetrahedron' {
            [CompletionResult]::new('--edge-length', '--edge-length', [CompletionResultType]::ParameterName, 'Edge length')
            [CompletionResult]::new('--center', '--center', [CompletionResultType]::ParameterName, 'Centre')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;dodecahedron' {
            [CompletionResult]::new('--radius', '--radius', [CompletionResultType]::ParameterName, 'Circumradius')
            [CompletionResult]::new('--center', '--center', [CompletionResultType]::ParameterName, 'Centre')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;generate;help' {
            [CompletionResult]::new('box', 'box', [CompletionResultType]::ParameterValue, 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`')
            [CompletionResult]::new('icosphere', 'icosphere', [CompletionResultType]::ParameterValue, 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)')
            [CompletionResult]::new('cylinder', 'cylinder', [CompletionResultType]::ParameterValue, 'Cylinder, or conical frustum, from p0 to p1')
            [CompletionResult]::new('tube', 'tube', [CompletionResultType]::ParameterValue, 'Tube: a frustum with an axial hole')
            [CompletionResult]::new('tetrahedron', 'tetrahedron', [CompletionResultType]::ParameterValue, 'Regular tetrahedron (one tet and its four faces)')
            [CompletionResult]::new('dodecahedron', 'dodecahedron', [CompletionResultType]::ParameterValue, 'Regular dodecahedron (pentagons fanned into 36 triangles)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;generate;help;box' {
            break
        }
        'pymesh;generate;help;icosphere' {
            break
        }
        'pymesh;generate;help;cylinder' {
            break
        }
        'pymesh;generate;help;tube' {
            break
        }
        'pymesh;generate;help;tetrahedron' {
            break
        }
        'pymesh;generate;help;dodecahedron' {
            break
        }
        'pymesh;generate;help;help' {
            break
        }
        'pymesh;info' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('--require', '--require', [CompletionResultType]::ParameterName, 'Exit 1 unless every listed property holds (comma-separated check names, e.g. closed,manifold)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-x', '-x', [CompletionResultType]::ParameterName, 'Add connectivity, duplicates, degeneracies, manifoldness, orientation')
            [CompletionResult]::new('--extended', '--extended', [CompletionResultType]::ParameterName, 'Add connectivity, duplicates, degeneracies, manifoldness, orientation')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the JSON')
            [CompletionResult]::new('--json', '--json', [CompletionResultType]::ParameterName, 'Print JSON even when stdout is a terminal (which otherwise gets a table)')
            [CompletionResult]::new('--quality', '--quality', [CompletionResultType]::ParameterName, 'Add `quality`: statistics of the element quality measures (aspect ratio, edge ratio, radius ratios, angles, AMIPS, symmetric Dirichlet) of the faces, or of the tets')
            [CompletionResult]::new('--self-intersection', '--self-intersection', [CompletionResultType]::ParameterName, 'Add self_intersect, num_self_intersections, num_coplanar_intersecting_faces (exact; 3D triangle meshes, else null)')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add read and compute timings (seconds)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;check' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--closed', '--closed', [CompletionResultType]::ParameterName, 'No boundary edges')
            [CompletionResult]::new('--manifold', '--manifold', [CompletionResultType]::ParameterName, 'Edge- and vertex-manifold')
            [CompletionResult]::new('--edge-manifold', '--edge-manifold', [CompletionResultType]::ParameterName, 'Every edge has at most two faces')
            [CompletionResult]::new('--vertex-manifold', '--vertex-manifold', [CompletionResultType]::ParameterName, 'Every vertex''s faces form a single fan')
            [CompletionResult]::new('--oriented', '--oriented', [CompletionResultType]::ParameterName, 'Consistently oriented faces')
            [CompletionResult]::new('--single-component', '--single-component', [CompletionResultType]::ParameterName, 'One connected component')
            [CompletionResult]::new('--no-degenerated-faces', '--no-degenerated-faces', [CompletionResultType]::ParameterName, 'No exactly degenerate faces')
            [CompletionResult]::new('--no-duplicated-faces', '--no-duplicated-faces', [CompletionResultType]::ParameterName, 'No faces with the same vertex set')
            [CompletionResult]::new('--no-duplicated-vertices', '--no-duplicated-vertices', [CompletionResultType]::ParameterName, 'No vertices with equal coordinates')
            [CompletionResult]::new('--no-isolated-vertices', '--no-isolated-vertices', [CompletionResultType]::ParameterName, 'No vertices unused by faces and voxels')
            [CompletionResult]::new('--no-inverted-tets', '--no-inverted-tets', [CompletionResultType]::ParameterName, 'No inverted or flat tets')
            [CompletionResult]::new('--json', '--json', [CompletionResultType]::ParameterName, 'Print the results as a JSON object instead of lines')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;convert' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--drop-zero-dim', '--drop-zero-dim', [CompletionResultType]::ParameterName, 'Turn a flat 3D mesh (every z exactly 0) into a 2D one, as load_mesh(drop_zero_dim=True)')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;attribute' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('--add', '--add', [CompletionResultType]::ParameterName, 'Predefined attributes to compute (comma-separated, repeatable; see --list)')
            [CompletionResult]::new('--convert', '--convert', [CompletionResultType]::ParameterName, 'Attribute to move to another element kind (stored, or predefined and computed)')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The element kind --convert moves to')
            [CompletionResult]::new('--as', '--as', [CompletionResultType]::ParameterName, 'Name of the --convert result (default: NAME with its domain prefix replaced)')
            [CompletionResult]::new('--rename', '--rename', [CompletionResultType]::ParameterName, 'Rename attribute OLD to NEW (repeatable)')
            [CompletionResult]::new('--remove', '--remove', [CompletionResultType]::ParameterName, 'Remove an attribute (comma-separated, repeatable)')
            [CompletionResult]::new('--import', '--import', [CompletionResultType]::ParameterName, 'Attribute values from a .dmat, .csv or .txt file: one row per element of --domain')
            [CompletionResult]::new('--formula', '--formula', [CompletionResultType]::ParameterName, 'Attribute values from a formula evaluated for every element of --domain')
            [CompletionResult]::new('--name', '--name', [CompletionResultType]::ParameterName, 'Name of the --import or --formula attribute')
            [CompletionResult]::new('--domain', '--domain', [CompletionResultType]::ParameterName, 'Element kind of the --import or --formula attribute')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--list', '--list', [CompletionResultType]::ParameterName, 'Print every predefined attribute: name, domain and meaning')
            [CompletionResult]::new('--json', '--json', [CompletionResultType]::ParameterName, 'With --list: print a JSON array instead of lines')
            [CompletionResult]::new('--all', '--all', [CompletionResultType]::ParameterName, 'Compute every predefined attribute defined on this mesh')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;highlight' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-nan' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-isolated-vertices' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-duplicated-vertices' {
            [CompletionResult]::new('--tol', '--tol', [CompletionResultType]::ParameterName, 'Merge distance (0 = identical coordinates only)')
            [CompletionResult]::new('--importance', '--importance', [CompletionResultType]::ParameterName, 'A vertex attribute of the input: within a group, the vertex with the largest value stays')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-duplicated-faces' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--fins-only', '--fins-only', [CompletionResultType]::ParameterName, 'Remove only pairs of opposite orientation')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;separate' {
            [CompletionResult]::new('-c', '-c', [CompletionResultType]::ParameterName, 'What connects elements')
            [CompletionResult]::new('--connectivity', '--connectivity', [CompletionResultType]::ParameterName, 'What connects elements')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--highlight', '--highlight', [CompletionResultType]::ParameterName, 'One output with a component_index attribute instead of one file per component')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;merge' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the source maps in the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;submesh' {
            [CompletionResult]::new('--faces', '--faces', [CompletionResultType]::ParameterName, 'Elements to keep: comma-separated indices and ranges (a-b, inclusive)')
            [CompletionResult]::new('--elements', '--elements', [CompletionResultType]::ParameterName, 'Elements to keep: comma-separated indices and ranges (a-b, inclusive)')
            [CompletionResult]::new('-n', '-n', [CompletionResultType]::ParameterName, 'Rings of neighbours to add')
            [CompletionResult]::new('--rings', '--rings', [CompletionResultType]::ParameterName, 'Rings of neighbours to add')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;tet-boundary' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;transform' {
            [CompletionResult]::new('--scale', '--scale', [CompletionResultType]::ParameterName, 'One factor, or one per axis (S or SX,SY[,SZ])')
            [CompletionResult]::new('--rotate', '--rotate', [CompletionResultType]::ParameterName, 'AXIS,DEGREES with AXIS x, y, z or three numbers')
            [CompletionResult]::new('--translate', '--translate', [CompletionResultType]::ParameterName, 'Offset (X,Y[,Z])')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;collapse' {
            [CompletionResult]::new('--abs-threshold', '--abs-threshold', [CompletionResultType]::ParameterName, 'Absolute length threshold')
            [CompletionResult]::new('--rel-threshold', '--rel-threshold', [CompletionResultType]::ParameterName, 'Threshold as a multiple of the average edge length')
            [CompletionResult]::new('--feature-angle', '--feature-angle', [CompletionResultType]::ParameterName, 'Dihedral angle in degrees above which an edge is a feature')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--preserve-feature', '--preserve-feature', [CompletionResultType]::ParameterName, 'Keep feature edges and corners')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;fix' {
            [CompletionResult]::new('--detail', '--detail', [CompletionResultType]::ParameterName, 'Target resolution')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remesh' {
            [CompletionResult]::new('-l', '-l', [CompletionResultType]::ParameterName, 'Target edge length L')
            [CompletionResult]::new('--target-edge-length', '--target-edge-length', [CompletionResultType]::ParameterName, 'Target edge length L')
            [CompletionResult]::new('--iterations', '--iterations', [CompletionResultType]::ParameterName, 'Rounds of split, collapse, flip, smooth, project')
            [CompletionResult]::new('--feature-angle', '--feature-angle', [CompletionResultType]::ParameterName, 'Dihedral angle in degrees above which an edge is a feature (default: none)')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--no-project', '--no-project', [CompletionResultType]::ParameterName, 'Do not project onto the input surface after smoothing')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-degenerated-triangles' {
            [CompletionResult]::new('--num-iterations', '--num-iterations', [CompletionResultType]::ParameterName, 'Rounds of merging and splitting at most')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;remove-obtuse-triangles' {
            [CompletionResult]::new('--max-angle', '--max-angle', [CompletionResultType]::ParameterName, 'Largest corner angle allowed, in degrees (over 90, under 180)')
            [CompletionResult]::new('--max-iterations', '--max-iterations', [CompletionResultType]::ParameterName, 'Rounds of splitting at most')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;split' {
            [CompletionResult]::new('-l', '-l', [CompletionResultType]::ParameterName, 'Longest edge allowed')
            [CompletionResult]::new('--max-edge-length', '--max-edge-length', [CompletionResultType]::ParameterName, 'Longest edge allowed')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;subdivide' {
            [CompletionResult]::new('--method', '--method', [CompletionResultType]::ParameterName, 'Scheme')
            [CompletionResult]::new('--order', '--order', [CompletionResultType]::ParameterName, 'Number of 1-to-4 steps')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;quad-to-tri' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-s', '-s', [CompletionResultType]::ParameterName, 'Four triangles per quad around a new centre vertex')
            [CompletionResult]::new('--keep-symmetry', '--keep-symmetry', [CompletionResultType]::ParameterName, 'Four triangles per quad around a new centre vertex')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;hex-to-tet' {
            [CompletionResult]::new('--subdiv-order', '--subdiv-order', [CompletionResultType]::ParameterName, 'Split each hex into 8 this many times first')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-s', '-s', [CompletionResultType]::ParameterName, '24 tets per hex around face and cell centres')
            [CompletionResult]::new('--keep-symmetry', '--keep-symmetry', [CompletionResultType]::ParameterName, '24 tets per hex around face and cell centres')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;tet-to-hex' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;self-intersections' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Also write the pairs as an n×2 matrix (.dmat), atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Also write the pairs as an n×2 matrix (.dmat), atomically')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;resolve-self-intersection' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;boolean' {
            [CompletionResult]::new('--op', '--op', [CompletionResultType]::ParameterName, 'The operation')
            [CompletionResult]::new('--engine', '--engine', [CompletionResultType]::ParameterName, 'Engine (PyMesh''s names; all 3D ones are the exact arrangement engine)')
            [CompletionResult]::new('--fill-rule', '--fill-rule', [CompletionResultType]::ParameterName, '2D: which winding numbers are inside each operand')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put source and source_face (one entry per face) in the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;csg' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put source and source_face in the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;self-union' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;outer-hull' {
            [CompletionResult]::new('--engine', '--engine', [CompletionResultType]::ParameterName, 'Engine name (PyMesh''s `auto` and `igl` are this exact engine)')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-R', '-R ', [CompletionResultType]::ParameterName, 'Peel every layer, one output file each')
            [CompletionResult]::new('--all-layers', '--all-layers', [CompletionResultType]::ParameterName, 'Peel every layer, one output file each')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;cells' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--cell-meshes', '--cell-meshes', [CompletionResultType]::ParameterName, 'Also write each cell''s boundary as its own mesh')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the report; without it the report holds the counts')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;offset' {
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'How far to move the boundary (negative: inwards)')
            [CompletionResult]::new('--distance', '--distance', [CompletionResultType]::ParameterName, 'How far to move the boundary (negative: inwards)')
            [CompletionResult]::new('--arc-tolerance', '--arc-tolerance', [CompletionResultType]::ParameterName, 'Largest distance between the rounded joins and the true arcs')
            [CompletionResult]::new('--fill-rule', '--fill-rule', [CompletionResultType]::ParameterName, 'Which winding numbers are inside the input')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;triangulate' {
            [CompletionResult]::new('--min-angle', '--min-angle', [CompletionResultType]::ParameterName, 'Lower bound on triangle angles, degrees (0: no quality refinement)')
            [CompletionResult]::new('--max-area', '--max-area', [CompletionResultType]::ParameterName, 'Maximum triangle area (default: unbounded)')
            [CompletionResult]::new('--max-areas', '--max-areas', [CompletionResultType]::ParameterName, 'Per-triangle area bounds from this face attribute of an input mesh (<= 0: none)')
            [CompletionResult]::new('--holes', '--holes', [CompletionResultType]::ParameterName, 'Hole seed points, as x y pairs (`--holes 0.5 0.5 2 2`)')
            [CompletionResult]::new('--max-steiner', '--max-steiner', [CompletionResultType]::ParameterName, 'Maximum number of Steiner points (default: unbounded)')
            [CompletionResult]::new('--max-num-steiner-points', '--max-num-steiner-points', [CompletionResultType]::ParameterName, 'Maximum number of Steiner points (default: unbounded)')
            [CompletionResult]::new('--algorithm', '--algorithm', [CompletionResultType]::ParameterName, 'Triangle''s Delaunay algorithm (accepted for compatibility)')
            [CompletionResult]::new('--verbosity', '--verbosity', [CompletionResultType]::ParameterName, 'PyMesh''s verbosity (0-4); the report says what happened, so it only adds -v output')
            [CompletionResult]::new('--voronoi', '--voronoi', [CompletionResultType]::ParameterName, 'Also write the Voronoi diagram of the output vertices (.json, .wire or .obj)')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--auto-hole-detection', '--auto-hole-detection', [CompletionResultType]::ParameterName, 'Holes from the winding numbers of the oriented segments (winding 0 = hole)')
            [CompletionResult]::new('--keep-convex-hull', '--keep-convex-hull', [CompletionResultType]::ParameterName, 'Keep every triangle of the convex hull (the hull becomes a boundary)')
            [CompletionResult]::new('--conforming-delaunay', '--conforming-delaunay', [CompletionResultType]::ParameterName, 'Conforming Delaunay: split segments until every triangle is Delaunay')
            [CompletionResult]::new('--no-split-boundary', '--no-split-boundary', [CompletionResultType]::ParameterName, 'Never split segments on the domain''s boundary (the angle bound may then fail there)')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;retriangulate' {
            [CompletionResult]::new('-a', '-a', [CompletionResultType]::ParameterName, 'Largest triangle area')
            [CompletionResult]::new('--max-area', '--max-area', [CompletionResultType]::ParameterName, 'Largest triangle area')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'The sizing tolerance: target edge lengths lie in [0.1·TOL, TOL] (default: the bounding-box diagonal / 20)')
            [CompletionResult]::new('--min-angle', '--min-angle', [CompletionResultType]::ParameterName, 'Lower bound on triangle angles, degrees (0: no quality refinement)')
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--boundary-sizing', '--boundary-sizing', [CompletionResultType]::ParameterName, 'Grade the triangles by their distance to the boundary (refine_triangulation.py)')
            [CompletionResult]::new('--no-split-boundary', '--no-split-boundary', [CompletionResultType]::ParameterName, 'Never split the boundary''s segments')
            [CompletionResult]::new('--no-steiner-points', '--no-steiner-points', [CompletionResultType]::ParameterName, 'Add no Steiner points (only the mesh''s own vertices are used)')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;tetrahedralize' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--points', '--points', [CompletionResultType]::ParameterName, 'Tetrahedralize the input''s vertices, ignoring its faces and cells')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;minkowski' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;hull' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('--engine', '--engine', [CompletionResultType]::ParameterName, 'PyMesh''s engine names, accepted for compatibility: every one is pymesh''s exact hull')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--maps', '--maps', [CompletionResultType]::ParameterName, 'Also put source_vertex (one input index per hull vertex) in the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire' {
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('info', 'info', [CompletionResultType]::ParameterValue, 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout')
            [CompletionResult]::new('trim', 'trim', [CompletionResultType]::ParameterValue, 'Remove dangling edges repeatedly (PyMesh''s trim), then unused vertices')
            [CompletionResult]::new('scale', 'scale', [CompletionResultType]::ParameterValue, 'Scale by one factor or one per axis')
            [CompletionResult]::new('center', 'center', [CompletionResultType]::ParameterValue, 'Translate the bounding-box centre to the origin')
            [CompletionResult]::new('symmetry', 'symmetry', [CompletionResultType]::ParameterValue, 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON')
            [CompletionResult]::new('from-mesh', 'from-mesh', [CompletionResultType]::ParameterValue, 'A mesh''s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;wire;info' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the JSON')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;trim' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;scale' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('--factor', '--factor', [CompletionResultType]::ParameterName, 'One factor, or one per axis')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;center' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;symmetry' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the JSON')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;from-mesh' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'The dual graph: element centroids joined across shared sides')
            [CompletionResult]::new('--dual', '--dual', [CompletionResultType]::ParameterName, 'The dual graph: element centroids joined across shared sides')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;wire;help' {
            [CompletionResult]::new('info', 'info', [CompletionResultType]::ParameterValue, 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout')
            [CompletionResult]::new('trim', 'trim', [CompletionResultType]::ParameterValue, 'Remove dangling edges repeatedly (PyMesh''s trim), then unused vertices')
            [CompletionResult]::new('scale', 'scale', [CompletionResultType]::ParameterValue, 'Scale by one factor or one per axis')
            [CompletionResult]::new('center', 'center', [CompletionResultType]::ParameterValue, 'Translate the bounding-box centre to the origin')
            [CompletionResult]::new('symmetry', 'symmetry', [CompletionResultType]::ParameterValue, 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON')
            [CompletionResult]::new('from-mesh', 'from-mesh', [CompletionResultType]::ParameterValue, 'A mesh''s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;wire;help;info' {
            break
        }
        'pymesh;wire;help;trim' {
            break
        }
        'pymesh;wire;help;scale' {
            break
        }
        'pymesh;wire;help;center' {
            break
        }
        'pymesh;wire;help;symmetry' {
            break
        }
        'pymesh;wire;help;from-mesh' {
            break
        }
        'pymesh;wire;help;help' {
            break
        }
        'pymesh;inflate' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'Uniform thickness (a diameter)')
            [CompletionResult]::new('--thickness', '--thickness', [CompletionResultType]::ParameterName, 'Uniform thickness (a diameter)')
            [CompletionResult]::new('--thickness-file', '--thickness-file', [CompletionResultType]::ParameterName, 'One thickness per vertex (or per edge with --per-edge): .txt/.csv numbers or .dmat')
            [CompletionResult]::new('--parameters', '--parameters', [CompletionResultType]::ParameterName, 'PyMesh''s parameters: a modifier or DOF JSON (thickness/offset per symmetry orbit)')
            [CompletionResult]::new('--profile', '--profile', [CompletionResultType]::ParameterName, 'Sides of the regular cross-section polygon (3D networks)')
            [CompletionResult]::new('--refine-order', '--refine-order', [CompletionResultType]::ParameterName, 'Subdivision steps after inflation')
            [CompletionResult]::new('--refine-method', '--refine-method', [CompletionResultType]::ParameterName, 'Subdivision scheme')
            [CompletionResult]::new('--pipe-aspect', '--pipe-aspect', [CompletionResultType]::ParameterName, 'Pipe segments are about ASPECT × thickness long (PyMesh''s aspect_max; 0: one segment)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--per-vertex', '--per-vertex', [CompletionResultType]::ParameterName, '--thickness-file holds one value per vertex (the default)')
            [CompletionResult]::new('--per-edge', '--per-edge', [CompletionResultType]::ParameterName, '--thickness-file holds one value per edge')
            [CompletionResult]::new('--periodic', '--periodic', [CompletionResultType]::ParameterName, 'Inflate a periodic unit cell and clip it to its bounding box')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;tile' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('--bbox', '--bbox', [CompletionResultType]::ParameterName, 'The box: MIN then MAX corner (4 or 6 numbers)')
            [CompletionResult]::new('--reps', '--reps', [CompletionResultType]::ParameterName, 'Cells per axis (with --bbox)')
            [CompletionResult]::new('--guide-mesh', '--guide-mesh', [CompletionResultType]::ParameterName, 'A guide mesh: hexes or tets (3D), quads or triangles (2D)')
            [CompletionResult]::new('--parameters', '--parameters', [CompletionResultType]::ParameterName, 'PyMesh''s parameters (modifier or DOF JSON) for the pattern')
            [CompletionResult]::new('--config', '--config', [CompletionResultType]::ParameterName, 'A microstructure_gen.py config')
            [CompletionResult]::new('--inflate', '--inflate', [CompletionResultType]::ParameterName, 'Inflate the tiling with this thickness (where no parameter applies)')
            [CompletionResult]::new('--profile', '--profile', [CompletionResultType]::ParameterName, 'Sides of the regular cross-section polygon (3D networks)')
            [CompletionResult]::new('--refine-order', '--refine-order', [CompletionResultType]::ParameterName, 'Subdivision steps after inflation')
            [CompletionResult]::new('--refine-method', '--refine-method', [CompletionResultType]::ParameterName, 'Subdivision scheme')
            [CompletionResult]::new('--pipe-aspect', '--pipe-aspect', [CompletionResultType]::ParameterName, 'Pipe segments are about ASPECT × thickness long (PyMesh''s aspect_max; 0: one segment)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;winding' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('--beta', '--beta', [CompletionResultType]::ParameterName, 'Accuracy of the fast method: nodes nearer than beta × their radius are opened')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--exact', '--exact', [CompletionResultType]::ParameterName, 'The direct sum over every triangle instead of the fast approximation')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;distance' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('--beta', '--beta', [CompletionResultType]::ParameterName, 'Accuracy of the fast winding numbers that decide the sign')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--signed', '--signed', [CompletionResultType]::ParameterName, 'Also the signed distance (negative inside, by the winding number)')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;slice' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('--direction', '--direction', [CompletionResultType]::ParameterName, 'Direction orthogonal to the slices (PyMesh''s --axis)')
            [CompletionResult]::new('-N', '-N ', [CompletionResultType]::ParameterName, 'Number of slices, evenly spaced inside the mesh''s extent')
            [CompletionResult]::new('--n', '--n', [CompletionResultType]::ParameterName, 'Number of slices, evenly spaced inside the mesh''s extent')
            [CompletionResult]::new('--heights', '--heights', [CompletionResultType]::ParameterName, 'Explicit plane offsets along the unit direction')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;diff' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-n', '-n', [CompletionResultType]::ParameterName, 'Sample points in the joint bounding box')
            [CompletionResult]::new('--num-samples', '--num-samples', [CompletionResultType]::ParameterName, 'Sample points in the joint bounding box')
            [CompletionResult]::new('--seed', '--seed', [CompletionResultType]::ParameterName, 'Seed of the sample sequence')
            [CompletionResult]::new('--beta', '--beta', [CompletionResultType]::ParameterName, 'Accuracy of the fast winding numbers')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the report to PATH instead of stdout')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--no-exact', '--no-exact', [CompletionResultType]::ParameterName, 'Skip the exact boolean symmetric difference')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;assemble' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format: mtx, npz, dmat, txt (default: from the extension)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format: mtx, npz, dmat, txt (default: from the extension)')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout)')
            [CompletionResult]::new('--young', '--young', [CompletionResultType]::ParameterName, 'Young''s modulus E')
            [CompletionResult]::new('--poisson', '--poisson', [CompletionResultType]::ParameterName, 'Poisson''s ratio (3D: below 0.5; 2D plane stress: below 1)')
            [CompletionResult]::new('--density', '--density', [CompletionResultType]::ParameterName, 'Mass density')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report')
            [CompletionResult]::new('--general', '--general', [CompletionResultType]::ParameterName, 'Store symmetric matrices in full ("general") in Matrix Market')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;solve' {
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format: mtx, npz, dmat, txt (default: from the extension)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format: mtx, npz, dmat, txt (default: from the extension)')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout)')
            [CompletionResult]::new('--solver', '--solver', [CompletionResultType]::ParameterName, 'The solver')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Relative residual at which iterative solvers stop')
            [CompletionResult]::new('--max-iterations', '--max-iterations', [CompletionResultType]::ParameterName, 'Iteration limit of iterative solvers (default: 2 x columns)')
            [CompletionResult]::new('--preconditioner', '--preconditioner', [CompletionResultType]::ParameterName, 'Preconditioner of iterative solvers')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;geodesic' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('--source', '--source', [CompletionResultType]::ParameterName, 'Source vertex')
            [CompletionResult]::new('--time-factor', '--time-factor', [CompletionResultType]::ParameterName, 'Heat time in units of the squared mean edge length (Crane et al.''s m; 1 = t = h^2)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;smooth' {
            [CompletionResult]::new('--input-format', '--input-format', [CompletionResultType]::ParameterName, 'Input format (default: from the extension; for stdin, sniffed from the content)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output file, `-` for stdout. Written atomically')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Output format (default: from the output extension; required for stdout)')
            [CompletionResult]::new('--quantization', '--quantization', [CompletionResultType]::ParameterName, 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)')
            [CompletionResult]::new('--msh-version', '--msh-version', [CompletionResultType]::ParameterName, 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1')
            [CompletionResult]::new('--report', '--report', [CompletionResultType]::ParameterName, 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)')
            [CompletionResult]::new('--time-step', '--time-step', [CompletionResultType]::ParameterName, 'Time step')
            [CompletionResult]::new('--iterations', '--iterations', [CompletionResultType]::ParameterName, 'Number of steps (PyMesh''s --num-itrs)')
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--ascii', '--ascii', [CompletionResultType]::ParameterName, 'Write the text encoding of a format that has a binary one (PLY, STL)')
            [CompletionResult]::new('--float', '--float', [CompletionResultType]::ParameterName, 'Write 32-bit floats instead of doubles')
            [CompletionResult]::new('--pretty', '--pretty', [CompletionResultType]::ParameterName, 'Pretty-print the report')
            [CompletionResult]::new('--timings', '--timings', [CompletionResultType]::ParameterName, 'Add timings (seconds) to the report; off by default so reports are reproducible')
            [CompletionResult]::new('--use-graph-laplacian', '--use-graph-laplacian', [CompletionResultType]::ParameterName, 'Use the graph Laplacian instead of the cotangent Laplacian')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;completions' {
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;man' {
            [CompletionResult]::new('-j', '-j', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('--threads', '--threads', [CompletionResultType]::ParameterName, 'Worker threads (default: all cores). Output is identical for any value')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Print less (no warnings, no progress, no check summary)')
            [CompletionResult]::new('-v', '-v', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('--verbose', '--verbose', [CompletionResultType]::ParameterName, 'Print more about what is done (repeatable)')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            break
        }
        'pymesh;help' {
            [CompletionResult]::new('generate', 'generate', [CompletionResultType]::ParameterValue, 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)')
            [CompletionResult]::new('info', 'info', [CompletionResultType]::ParameterValue, 'Print PyMesh''s meshstat report of each mesh as JSON')
            [CompletionResult]::new('check', 'check', [CompletionResultType]::ParameterValue, 'Check mesh properties; exit 0 when all hold, 1 when one fails')
            [CompletionResult]::new('convert', 'convert', [CompletionResultType]::ParameterValue, 'Convert between formats, keeping attributes where the output format can hold them')
            [CompletionResult]::new('attribute', 'attribute', [CompletionResultType]::ParameterValue, 'Add, convert, import, rename and remove attributes; --list the predefined ones')
            [CompletionResult]::new('highlight', 'highlight', [CompletionResultType]::ParameterValue, 'Mark what is wrong with a mesh as per-element attributes (PyMesh''s highlight_*.py)')
            [CompletionResult]::new('remove-nan', 'remove-nan', [CompletionResultType]::ParameterValue, 'Replace NaN/infinite vertex coordinates by their neighbours'' mean')
            [CompletionResult]::new('remove-isolated-vertices', 'remove-isolated-vertices', [CompletionResultType]::ParameterValue, 'Remove vertices no face or voxel uses')
            [CompletionResult]::new('remove-duplicated-vertices', 'remove-duplicated-vertices', [CompletionResultType]::ParameterValue, 'Merge vertices at the same place (or within --tol), keeping the most important')
            [CompletionResult]::new('remove-duplicated-faces', 'remove-duplicated-faces', [CompletionResultType]::ParameterValue, 'Remove duplicated faces by PyMesh''s dominant-orientation rule (or fins only)')
            [CompletionResult]::new('separate', 'separate', [CompletionResultType]::ParameterValue, 'Split a mesh into its connected components (one file each, or --highlight)')
            [CompletionResult]::new('merge', 'merge', [CompletionResultType]::ParameterValue, 'Concatenate meshes, recording which input each element came from')
            [CompletionResult]::new('submesh', 'submesh', [CompletionResultType]::ParameterValue, 'Extract listed faces (or voxels) grown by rings of neighbours')
            [CompletionResult]::new('tet-boundary', 'tet-boundary', [CompletionResultType]::ParameterValue, 'The boundary surface of a tet or hex mesh')
            [CompletionResult]::new('transform', 'transform', [CompletionResultType]::ParameterValue, 'Scale, rotate (about the bounding-box centre) and translate')
            [CompletionResult]::new('collapse', 'collapse', [CompletionResultType]::ParameterValue, 'Collapse short edges, shortest first, keeping the surface manifold (and features)')
            [CompletionResult]::new('fix', 'fix', [CompletionResultType]::ParameterValue, 'Repair a scanned or CAD surface: PyMesh''s fix_mesh.py pipeline')
            [CompletionResult]::new('remesh', 'remesh', [CompletionResultType]::ParameterValue, 'Isotropic remeshing to a target edge length, projected onto the input')
            [CompletionResult]::new('remove-degenerated-triangles', 'remove-degenerated-triangles', [CompletionResultType]::ParameterValue, 'Remove exactly degenerate triangles (no new vertices, exact predicates)')
            [CompletionResult]::new('remove-obtuse-triangles', 'remove-obtuse-triangles', [CompletionResultType]::ParameterValue, 'Split triangles with a corner above a maximum angle')
            [CompletionResult]::new('split', 'split', [CompletionResultType]::ParameterValue, 'Split edges longer than a length until none is left')
            [CompletionResult]::new('subdivide', 'subdivide', [CompletionResultType]::ParameterValue, 'Subdivide triangles 1-to-4, simple or Loop')
            [CompletionResult]::new('quad-to-tri', 'quad-to-tri', [CompletionResultType]::ParameterValue, 'Split quads into triangles')
            [CompletionResult]::new('hex-to-tet', 'hex-to-tet', [CompletionResultType]::ParameterValue, 'Split hexes into tets (6 or 24 per hex)')
            [CompletionResult]::new('tet-to-hex', 'tet-to-hex', [CompletionResultType]::ParameterValue, 'Split tets into hexes (4 per tet)')
            [CompletionResult]::new('self-intersections', 'self-intersections', [CompletionResultType]::ParameterValue, 'List the pairs of faces that intersect (exact; touching at shared elements is not)')
            [CompletionResult]::new('resolve-self-intersection', 'resolve-self-intersection', [CompletionResultType]::ParameterValue, 'Split faces along their intersections so they meet only at vertices and edges')
            [CompletionResult]::new('boolean', 'boolean', [CompletionResultType]::ParameterValue, 'Union, intersection, difference or symmetric difference of two meshes, exactly')
            [CompletionResult]::new('csg', 'csg', [CompletionResultType]::ParameterValue, 'Evaluate a CSG tree of meshes (PyMesh''s CSGTree JSON) in one arrangement')
            [CompletionResult]::new('self-union', 'self-union', [CompletionResultType]::ParameterValue, 'Union of a mesh with itself: resolve self-intersections and overlapping shells')
            [CompletionResult]::new('outer-hull', 'outer-hull', [CompletionResultType]::ParameterValue, 'The outer hull of a mesh (its outermost layer, or every layer), exactly')
            [CompletionResult]::new('cells', 'cells', [CompletionResultType]::ParameterValue, 'Partition space into the cells a mesh''s faces bound, with winding numbers')
            [CompletionResult]::new('offset', 'offset', [CompletionResultType]::ParameterValue, 'Offset a 2D region by a distance (round joins), through the exact 2D engine')
            [CompletionResult]::new('triangulate', 'triangulate', [CompletionResultType]::ParameterValue, 'Mesh a 2D domain (PSLG, points, polylines, a mesh) with Triangle''s options, exactly')
            [CompletionResult]::new('retriangulate', 'retriangulate', [CompletionResultType]::ParameterValue, 'Refine a planar triangle mesh under an area bound (PyMesh''s retriangulate.py)')
            [CompletionResult]::new('tetrahedralize', 'tetrahedralize', [CompletionResultType]::ParameterValue, 'Tetrahedralize a point set: the exact Delaunay tetrahedralization')
            [CompletionResult]::new('minkowski', 'minkowski', [CompletionResultType]::ParameterValue, 'Minkowski sum of a closed mesh with a polyline, exactly')
            [CompletionResult]::new('hull', 'hull', [CompletionResultType]::ParameterValue, 'Exact convex hull (2D or 3D) of a mesh''s vertices or a point set')
            [CompletionResult]::new('wire', 'wire', [CompletionResultType]::ParameterValue, 'Wire networks: info, trim, scale, center, symmetry orbits, from-mesh')
            [CompletionResult]::new('inflate', 'inflate', [CompletionResultType]::ParameterValue, 'Inflate a wire network into a closed triangle mesh (Hart''s joints and pipes)')
            [CompletionResult]::new('tile', 'tile', [CompletionResultType]::ParameterValue, 'Tile a wire pattern over a box or a guide mesh; --inflate to get the mesh')
            [CompletionResult]::new('winding', 'winding', [CompletionResultType]::ParameterValue, 'Generalised winding numbers of a mesh at query points (fast or --exact)')
            [CompletionResult]::new('distance', 'distance', [CompletionResultType]::ParameterValue, 'Squared distance, closest face and closest point of a mesh per query point')
            [CompletionResult]::new('slice', 'slice', [CompletionResultType]::ParameterValue, 'Planar cross-sections of a mesh as closed polylines')
            [CompletionResult]::new('diff', 'diff', [CompletionResultType]::ParameterValue, 'Volume of the symmetric difference of two solids (sampled and exact)')
            [CompletionResult]::new('assemble', 'assemble', [CompletionResultType]::ParameterValue, 'Assemble a FEM matrix (PyMesh''s Assembler) to Matrix Market, .npz or .dmat')
            [CompletionResult]::new('solve', 'solve', [CompletionResultType]::ParameterValue, 'Solve a sparse linear system A X = B (PyMesh''s SparseSolver)')
            [CompletionResult]::new('geodesic', 'geodesic', [CompletionResultType]::ParameterValue, 'Geodesic distance from a vertex by the heat method (PyMesh''s geodesic.py)')
            [CompletionResult]::new('smooth', 'smooth', [CompletionResultType]::ParameterValue, 'Implicit mean-curvature flow (PyMesh''s mean_curvature_flow.py)')
            [CompletionResult]::new('completions', 'completions', [CompletionResultType]::ParameterValue, 'Print a shell completion script (generates completions/)')
            [CompletionResult]::new('man', 'man', [CompletionResultType]::ParameterValue, 'Write man pages into a directory (generates man/)')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'pymesh;help;generate' {
            [CompletionResult]::new('box', 'box', [CompletionResultType]::ParameterValue, 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`')
            [CompletionResult]::new('icosphere', 'icosphere', [CompletionResultType]::ParameterValue, 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)')
            [CompletionResult]::new('cylinder', 'cylinder', [CompletionResultType]::ParameterValue, 'Cylinder, or conical frustum, from p0 to p1')
            [CompletionResult]::new('tube', 'tube', [CompletionResultType]::ParameterValue, 'Tube: a frustum with an axial hole')
            [CompletionResult]::new('tetrahedron', 'tetrahedron', [CompletionResultType]::ParameterValue, 'Regular tetrahedron (one tet and its four faces)')
            [CompletionResult]::new('dodecahedron', 'dodecahedron', [CompletionResultType]::ParameterValue, 'Regular dodecahedron (pentagons fanned into 36 triangles)')
            break
        }
        'pymesh;help;generate;box' {
            break
        }
        'pymesh;help;generate;icosphere' {
            break
        }
        'pymesh;help;generate;cylinder' {
            break
        }
        'pymesh;help;generate;tube' {
            break
        }
        'pymesh;help;generate;tetrahedron' {
            break
        }
        'pymesh;help;generate;dodecahedron' {
            break
        }
        'pymesh;help;info' {
            break
        }
        'pymesh;help;check' {
            break
        }
        'pymesh;help;convert' {
            break
        }
        'pymesh;help;attribute' {
            break
        }
        'pymesh;help;highlight' {
            break
        }
        'pymesh;help;remove-nan' {
            break
        }
        'pymesh;help;remove-isolated-vertices' {
            break
        }
        'pymesh;help;remove-duplicated-vertices' {
            break
        }
        'pymesh;help;remove-duplicated-faces' {
            break
        }
        'pymesh;help;separate' {
            break
        }
        'pymesh;help;merge' {
            break
        }
        'pymesh;help;submesh' {
            break
        }
        'pymesh;help;tet-boundary' {
            break
        }
        'pymesh;help;transform' {
            break
        }
        'pymesh;help;collapse' {
            break
        }
        'pymesh;help;fix' {
            break
        }
        'pymesh;help;remesh' {
            break
        }
        'pymesh;help;remove-degenerated-triangles' {
            break
        }
        'pymesh;help;remove-obtuse-triangles' {
            break
        }
        'pymesh;help;split' {
            break
        }
        'pymesh;help;subdivide' {
            break
        }
        'pymesh;help;quad-to-tri' {
            break
        }
        'pymesh;help;hex-to-tet' {
            break
        }
        'pymesh;help;tet-to-hex' {
            break
        }
        'pymesh;help;self-intersections' {
            break
        }
        'pymesh;help;resolve-self-intersection' {
            break
        }
        'pymesh;help;boolean' {
            break
        }
        'pymesh;help;csg' {
            break
        }
        'pymesh;help;self-union' {
            break
        }
        'pymesh;help;outer-hull' {
            break
        }
        'pymesh;help;cells' {
            break
        }
        'pymesh;help;offset' {
            break
        }
        'pymesh;help;triangulate' {
            break
        }
        'pymesh;help;retriangulate' {
            break
        }
        'pymesh;help;tetrahedralize' {
            break
        }
        'pymesh;help;minkowski' {
            break
        }
        'pymesh;help;hull' {
            break
        }
        'pymesh;help;wire' {
            [CompletionResult]::new('info', 'info', [CompletionResultType]::ParameterValue, 'Counts, bbox, centroid, lengths, valences and components as JSON on stdout')
            [CompletionResult]::new('trim', 'trim', [CompletionResultType]::ParameterValue, 'Remove dangling edges repeatedly (PyMesh''s trim), then unused vertices')
            [CompletionResult]::new('scale', 'scale', [CompletionResultType]::ParameterValue, 'Scale by one factor or one per axis')
            [CompletionResult]::new('center', 'center', [CompletionResultType]::ParameterValue, 'Translate the bounding-box centre to the origin')
            [CompletionResult]::new('symmetry', 'symmetry', [CompletionResultType]::ParameterValue, 'Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON')
            [CompletionResult]::new('from-mesh', 'from-mesh', [CompletionResultType]::ParameterValue, 'A mesh''s edge graph, or with --dual its element adjacency graph (mesh_to_wire.py)')
            break
        }
        'pymesh;help;wire;info' {
            break
        }
        'pymesh;help;wire;trim' {
            break
        }
        'pymesh;help;wire;scale' {
            break
        }
        'pymesh;help;wire;center' {
            break
        }
        'pymesh;help;wire;symmetry' {
            break
        }
        'pymesh;help;wire;from-mesh' {
            break
        }
        'pymesh;help;inflate' {
            break
        }
        'pymesh;help;tile' {
            break
        }
        'pymesh;help;winding' {
            break
        }
        'pymesh;help;distance' {
            break
        }
        'pymesh;help;slice' {
            break
        }
        'pymesh;help;diff' {
            break
        }
        'pymesh;help;assemble' {
            break
        }
        'pymesh;help;solve' {
            break
        }
        'pymesh;help;geodesic' {
            break
        }
        'pymesh;help;smooth' {
            break
        }
        'pymesh;help;completions' {
            break
        }
        'pymesh;help;man' {
            break
        }
        'pymesh;help;help' {
            break
        }
    })

    $completions.Where{ $_.CompletionText -like "$wordToComplete*" } |
        Sort-Object -Property ListItemText
}
