
use builtin;
use str;

set edit:completion:arg-completer[pymesh] = {|@words|
    fn spaces {|n|
        builtin:repeat $n ' ' | str:join ''
    }
    fn cand {|text desc|
        edit:complex-candidate $text &display=$text' '(spaces (- 14 (wcswidth $text)))$desc
    }
    var command = 'pymesh'
    for word $words[1..-1] {
        if (str:has-prefix $word '-') {
            break
        }
        set command = $command';'$word
    }
    var completions = [
        &'pymesh'= {
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
            cand generate 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)'
            cand info 'Print PyMesh''s meshstat report of each mesh as JSON'
            cand check 'Check mesh properties; exit 0 when all hold, 1 when one fails'
            cand convert 'Convert between formats, keeping attributes where the output format can hold them'
            cand attribute 'Add, convert, import, rename and remove attributes; --list the predefined ones'
            cand highlight 'Mark what is wrong with a mesh as per-element attributes (PyMesh''s highlight_*.py)'
            cand completions 'Print a shell completion script (generates completions/)'
            cand man 'Write man pages into a directory (generates man/)'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'pymesh;generate'= {
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
            cand box 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
            cand icosphere 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
            cand cylinder 'Cylinder, or conical frustum, from p0 to p1'
            cand tube 'Tube: a frustum with an axial hole'
            cand tetrahedron 'Regular tetrahedron (one tet and its four faces)'
            cand dodecahedron 'Regular dodecahedron (pentagons fanned into 36 triangles)'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'pymesh;generate;box'= {
            cand --box-min 'Min corner (2 numbers for 2D, 3 for 3D)'
            cand --box-max 'Max corner'
            cand --num-samples 'Cells per axis: one number for all axes, or one per axis'
            cand --subdiv-order 'Subdivide each cell into 2^(dim·order) sub-cells first'
            cand --using-simplex 'true: triangles/tets; false: quads/hexes'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --keep-symmetry 'Split cells so the connectivity keeps the box''s reflective symmetries'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;icosphere'= {
            cand --radius 'Sphere radius'
            cand --center 'Sphere centre'
            cand --refinement-order 'Number of midpoint subdivisions of the icosahedron'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;cylinder'= {
            cand --p0 'Bottom centre'
            cand --p1 'Top centre'
            cand --r0 'Bottom radius'
            cand --r1 'Top radius'
            cand --num-segments 'Segments of each circle'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;tube'= {
            cand --p0 'Bottom centre'
            cand --p1 'Top centre'
            cand --r0-out 'Bottom outer radius'
            cand --r1-out 'Top outer radius'
            cand --r0-in 'Bottom inner radius'
            cand --r1-in 'Top inner radius'
            cand --num-segments 'Segments of each circle'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --with-quad 'Quads instead of triangles'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;tetrahedron'= {
            cand --edge-length 'Edge length'
            cand --center 'Centre'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;dodecahedron'= {
            cand --radius 'Circumradius'
            cand --center 'Centre'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;generate;help'= {
            cand box 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
            cand icosphere 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
            cand cylinder 'Cylinder, or conical frustum, from p0 to p1'
            cand tube 'Tube: a frustum with an axial hole'
            cand tetrahedron 'Regular tetrahedron (one tet and its four faces)'
            cand dodecahedron 'Regular dodecahedron (pentagons fanned into 36 triangles)'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'pymesh;generate;help;box'= {
        }
        &'pymesh;generate;help;icosphere'= {
        }
        &'pymesh;generate;help;cylinder'= {
        }
        &'pymesh;generate;help;tube'= {
        }
        &'pymesh;generate;help;tetrahedron'= {
        }
        &'pymesh;generate;help;dodecahedron'= {
        }
        &'pymesh;generate;help;help'= {
        }
        &'pymesh;info'= {
            cand --input-format 'Input format (default: from the extension; for stdin, sniffed from the content)'
            cand --require 'Exit 1 unless every listed property holds (comma-separated check names, e.g. closed,manifold)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand -x 'Add connectivity, duplicates, degeneracies, manifoldness, orientation'
            cand --extended 'Add connectivity, duplicates, degeneracies, manifoldness, orientation'
            cand --pretty 'Pretty-print the JSON'
            cand --json 'Print JSON even when stdout is a terminal (which otherwise gets a table)'
            cand --quality 'Add `quality`: statistics of the element quality measures (aspect ratio, edge ratio, radius ratios, angles, AMIPS, symmetric Dirichlet) of the faces, or of the tets'
            cand --timings 'Add read and compute timings (seconds)'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;check'= {
            cand --input-format 'Input format (default: from the extension; for stdin, sniffed from the content)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --closed 'No boundary edges'
            cand --manifold 'Edge- and vertex-manifold'
            cand --edge-manifold 'Every edge has at most two faces'
            cand --vertex-manifold 'Every vertex''s faces form a single fan'
            cand --oriented 'Consistently oriented faces'
            cand --single-component 'One connected component'
            cand --no-degenerated-faces 'No exactly degenerate faces'
            cand --no-duplicated-faces 'No faces with the same vertex set'
            cand --no-duplicated-vertices 'No vertices with equal coordinates'
            cand --no-isolated-vertices 'No vertices unused by faces and voxels'
            cand --no-inverted-tets 'No inverted or flat tets'
            cand --json 'Print the results as a JSON object instead of lines'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;convert'= {
            cand --input-format 'Input format (default: from the extension; for stdin, sniffed from the content)'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --drop-zero-dim 'Turn a flat 3D mesh (every z exactly 0) into a 2D one, as load_mesh(drop_zero_dim=True)'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;attribute'= {
            cand --input-format 'Input format (default: from the extension; for stdin, sniffed from the content)'
            cand --add 'Predefined attributes to compute (comma-separated, repeatable; see --list)'
            cand --convert 'Attribute to move to another element kind (stored, or predefined and computed)'
            cand --to 'The element kind --convert moves to'
            cand --as 'Name of the --convert result (default: NAME with its domain prefix replaced)'
            cand --rename 'Rename attribute OLD to NEW (repeatable)'
            cand --remove 'Remove an attribute (comma-separated, repeatable)'
            cand --import 'Attribute values from a .dmat, .csv or .txt file: one row per element of --domain'
            cand --formula 'Attribute values from a formula evaluated for every element of --domain'
            cand --name 'Name of the --import or --formula attribute'
            cand --domain 'Element kind of the --import or --formula attribute'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --list 'Print every predefined attribute: name, domain and meaning'
            cand --json 'With --list: print a JSON array instead of lines'
            cand --all 'Compute every predefined attribute defined on this mesh'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;highlight'= {
            cand --input-format 'Input format (default: from the extension; for stdin, sniffed from the content)'
            cand -o 'Output file, `-` for stdout. Written atomically'
            cand --output 'Output file, `-` for stdout. Written atomically'
            cand -f 'Output format (default: from the output extension; required for stdout)'
            cand --format 'Output format (default: from the output extension; required for stdout)'
            cand --quantization 'Draco (.drc) position quantization in bits (default: none, positions stored losslessly)'
            cand --msh-version 'Gmsh version for .msh output: 2.2 (PyMesh''s) or 4.1'
            cand --report 'Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file)'
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand --ascii 'Write the text encoding of a format that has a binary one (PLY, STL)'
            cand --float 'Write 32-bit floats instead of doubles'
            cand --pretty 'Pretty-print the report'
            cand --timings 'Add timings (seconds) to the report; off by default so reports are reproducible'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;completions'= {
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;man'= {
            cand -j 'Worker threads (default: all cores). Output is identical for any value'
            cand --threads 'Worker threads (default: all cores). Output is identical for any value'
            cand -q 'Print less (no warnings, no progress, no check summary)'
            cand --quiet 'Print less (no warnings, no progress, no check summary)'
            cand -v 'Print more about what is done (repeatable)'
            cand --verbose 'Print more about what is done (repeatable)'
            cand -h 'Print help'
            cand --help 'Print help'
            cand -V 'Print version'
            cand --version 'Print version'
        }
        &'pymesh;help'= {
            cand generate 'Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron)'
            cand info 'Print PyMesh''s meshstat report of each mesh as JSON'
            cand check 'Check mesh properties; exit 0 when all hold, 1 when one fails'
            cand convert 'Convert between formats, keeping attributes where the output format can hold them'
            cand attribute 'Add, convert, import, rename and remove attributes; --list the predefined ones'
            cand highlight 'Mark what is wrong with a mesh as per-element attributes (PyMesh''s highlight_*.py)'
            cand completions 'Print a shell completion script (generates completions/)'
            cand man 'Write man pages into a directory (generates man/)'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'pymesh;help;generate'= {
            cand box 'Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`'
            cand icosphere 'Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices)'
            cand cylinder 'Cylinder, or conical frustum, from p0 to p1'
            cand tube 'Tube: a frustum with an axial hole'
            cand tetrahedron 'Regular tetrahedron (one tet and its four faces)'
            cand dodecahedron 'Regular dodecahedron (pentagons fanned into 36 triangles)'
        }
        &'pymesh;help;generate;box'= {
        }
        &'pymesh;help;generate;icosphere'= {
        }
        &'pymesh;help;generate;cylinder'= {
        }
        &'pymesh;help;generate;tube'= {
        }
        &'pymesh;help;generate;tetrahedron'= {
        }
        &'pymesh;help;generate;dodecahedron'= {
        }
        &'pymesh;help;info'= {
        }
        &'pymesh;help;check'= {
        }
        &'pymesh;help;convert'= {
        }
        &'pymesh;help;attribute'= {
        }
        &'pymesh;help;highlight'= {
        }
        &'pymesh;help;completions'= {
        }
        &'pymesh;help;man'= {
        }
        &'pymesh;help;help'= {
        }
    ]
    $completions[$command]
}
