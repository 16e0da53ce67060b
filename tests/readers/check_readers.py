#!/usr/bin/python3
"""Reads quadsplit's output in every format with real third-party readers.

Usage: check_readers.py WRITE_SAMPLE_EXECUTABLE

The executable writes the sample meshes of tests/sample_meshes.hpp (two_quads
and a warped 20x10 grid) into a temporary folder in every format (MSH 4.1
ASCII .msh, 4.1 binary _b.msh, 2.2 _22.msh, .vtu (raw appended), _inline.vtu
(inline base64), legacy .vtk (ASCII) and _b.vtk (binary), Abaqus .inp with
CPS4, _s4r.inp, _cpe4.inp, .svg, .png, and _labels.svg / _labels.png with
boundary tags and node numbers); this script then checks them with gmsh's
Python API, meshio, VTK and rsvg-convert.

The raw appended .vtu is the case meshio used to get wrong: it re-encodes raw
data as base64 array by array and rewrites offsets in place, so a rewritten
offset equal to a later raw offset swapped arrays (the two-quad mesh had one).
The arrays are therefore compared value by value with VTK's reading.

meshio 5.0 (Debian 12) knows the Abaqus types CPS4 and S4R but not CPE4 or
CAX4, so _cpe4.inp is checked as text only.

On VTK's scaled Jacobian: verdict's quad_scaled_jacobian is the minimum over
the corners of the corner cross product divided by the two edge lengths, like
ours, but it takes the sign relative to the quad's own normal (from its
diagonals), so a clockwise quad gets a positive value in VTK and a negative
one in quadsplit. For counter-clockwise quads (all our meshes) they agree.
"""
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import gmsh
import meshio
import numpy as np
import vtk

WRITE_SAMPLE = None
FOLDER = None

# name -> nodes, quads and the line elements expected per physical curve name
EXPECTED = {
    "two_quads": {
        "nodes": 6,
        "quads": 2,
        "curves": {"wall": 4, "ends": 2, "leader_5": 1},
        "boundary_tags": [3, 3, 3, 3, 3, 7],  # first boundary edge at each node
        # Abaqus: node set per boundary and leader tag, element set and face sets per boundary tag
        "nsets": {"WALL": 6, "ENDS": 4, "LEADER_5": 2},
        "elsets": {"DOMAIN": 2, "WALL": 2, "WALL_S1": 1 + 1, "WALL_S3": 2, "ENDS": 2, "ENDS_S2": 1, "ENDS_S4": 1},
    },
    "grid": {
        "nodes": 21 * 11,
        "quads": 200,
        "curves": {"bottom": 20, "right": 10, "top": 20, "boundary_4": 10, "cut": 10},
        "boundary_tags": None,
        "nsets": {"BOTTOM": 21, "RIGHT": 11, "TOP": 21, "BOUNDARY_4": 11, "CUT": 11},
        "elsets": {"DOMAIN": 200, "BOTTOM": 20, "BOTTOM_S1": 20, "RIGHT": 10, "RIGHT_S2": 10, "TOP": 20,
                   "TOP_S3": 20, "BOUNDARY_4": 10, "BOUNDARY_4_S4": 10},
    },
}


def path(name, ext):
    return os.path.join(FOLDER, name + ext)


def setUpModule():
    subprocess.run([WRITE_SAMPLE, FOLDER], check=True)


class GmshApi(unittest.TestCase):
    def setUp(self):
        gmsh.initialize()
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.logger.start()

    def tearDown(self):
        gmsh.logger.stop()
        gmsh.finalize()

    def check(self, name, variant=".msh"):
        want = EXPECTED[name]
        gmsh.open(path(name, variant))
        problems = [m for m in gmsh.logger.get() if m.startswith(("Warning", "Error"))]
        self.assertEqual(problems, [])

        node_tags, coords, _ = gmsh.model.mesh.getNodes()
        self.assertEqual(len(node_tags), want["nodes"])
        self.assertEqual(sorted(node_tags), list(range(1, want["nodes"] + 1)))

        types, element_tags, _ = gmsh.model.mesh.getElements(2)
        self.assertEqual(list(types), [3])
        self.assertEqual(len(element_tags[0]), want["quads"])

        groups = gmsh.model.getPhysicalGroups()
        surfaces = [t for d, t in groups if d == 2]
        self.assertEqual([gmsh.model.getPhysicalName(2, t) for t in surfaces], ["domain"])
        curves = {}
        for dim, tag in groups:
            if dim != 1:
                continue
            lines = 0
            for entity in gmsh.model.getEntitiesForPhysicalGroup(1, tag):
                etypes, etags, _ = gmsh.model.mesh.getElements(1, entity)
                self.assertEqual(list(etypes), [1])
                lines += len(etags[0])
            curves[gmsh.model.getPhysicalName(1, tag)] = lines
        self.assertEqual(curves, want["curves"])

        all_tags = np.concatenate([t for t in gmsh.model.mesh.getElements()[1]])
        self.assertEqual(len(set(all_tags.tolist())), len(all_tags), "element tags are unique")

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_two_quads_binary(self):
        self.check("two_quads", "_b.msh")

    def test_grid_binary(self):
        self.check("grid", "_b.msh")

    def test_two_quads_msh22(self):
        self.check("two_quads", "_22.msh")

    def test_grid_msh22(self):
        self.check("grid", "_22.msh")

    def test_variants_have_identical_nodes_and_quads(self):
        seen = []
        for variant in (".msh", "_b.msh", "_22.msh"):
            gmsh.open(path("grid", variant))
            tags, coords, _ = gmsh.model.mesh.getNodes()
            order = np.argsort(tags)
            _, _, quad_nodes = gmsh.model.mesh.getElements(2)
            seen.append((coords.reshape(-1, 3)[order], np.asarray(quad_nodes[0])))
            gmsh.clear()
        for coords, quads in seen[1:]:
            self.assertTrue(np.array_equal(coords, seen[0][0]))
            self.assertTrue(np.array_equal(quads, seen[0][1]))


class MeshioMsh(unittest.TestCase):
    def check(self, name, variant=".msh"):
        want = EXPECTED[name]
        mesh = meshio.read(path(name, variant))
        self.assertEqual(len(mesh.points), want["nodes"])
        self.assertEqual(len(mesh.cells_dict["quad"]), want["quads"])
        self.assertEqual(len(mesh.cells_dict["line"]), sum(want["curves"].values()))
        self.assertEqual(set(mesh.field_data), set(want["curves"]) | {"domain"})
        # Physical tags per cell: the quads are all in "domain".
        domain_tag = mesh.field_data["domain"][0]
        self.assertEqual(set(mesh.cell_data_dict["gmsh:physical"]["quad"].tolist()), {domain_tag})
        reference = meshio.read(path(name, ".msh"))
        self.assertTrue(np.array_equal(mesh.points, reference.points))
        self.assertTrue(np.array_equal(mesh.cells_dict["quad"], reference.cells_dict["quad"]))

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_binary(self):
        self.check("two_quads", "_b.msh")
        self.check("grid", "_b.msh")

    def test_msh22(self):
        self.check("two_quads", "_22.msh")
        self.check("grid", "_22.msh")


class MeshioVtk(unittest.TestCase):
    def check(self, name, variant=".vtk"):
        want = EXPECTED[name]
        mesh = meshio.read(path(name, variant))
        self.assertEqual(mesh.points.shape, (want["nodes"], 3))
        self.assertEqual(len(mesh.cells_dict["quad"]), want["quads"])
        xml = meshio.read(path(name, ".vtu"))
        self.assertTrue(np.array_equal(mesh.points, xml.points))
        self.assertTrue(np.array_equal(mesh.cells_dict["quad"], xml.cells_dict["quad"]))
        for field in ("scaled_jacobian", "min_angle", "max_angle", "aspect_ratio"):
            np.testing.assert_array_equal(mesh.cell_data_dict[field]["quad"].ravel(), xml.cell_data_dict[field]["quad"])
        self.assertEqual(mesh.point_data["boundary_tag"].ravel().tolist(), xml.point_data["boundary_tag"].tolist())

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_binary(self):
        self.check("two_quads", "_b.vtk")
        self.check("grid", "_b.vtk")


class MeshioAbaqus(unittest.TestCase):
    def check(self, name, variant=".inp", element="CPS4"):
        want = EXPECTED[name]
        file = path(name, variant)
        mesh = meshio.read(file, file_format="abaqus")
        self.assertEqual(len(mesh.points), want["nodes"])
        self.assertEqual(list(mesh.cells_dict), ["quad"])
        self.assertEqual(len(mesh.cells_dict["quad"]), want["quads"])
        self.assertEqual({k: len(v) for k, v in mesh.point_sets.items()}, want["nsets"])
        self.assertEqual({k: sum(len(b) for b in v) for k, v in mesh.cell_sets.items()}, want["elsets"])
        msh = meshio.read(path(name, ".msh"))
        self.assertTrue(np.array_equal(mesh.points[:, :2], msh.points[:, :2]))
        self.assertTrue(np.array_equal(mesh.cells_dict["quad"], msh.cells_dict["quad"]))
        with open(file) as f:
            text = f.read()
        self.assertIn(f"*ELEMENT, TYPE={element}, ELSET=DOMAIN\n", text)
        surfaces = [line for line in text.splitlines() if line.startswith("*SURFACE")]
        self.assertEqual(len(surfaces), sum(1 for k in want["elsets"] if k != "DOMAIN" and "_S" not in k))

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_s4r(self):
        self.check("grid", "_s4r.inp", "S4R")
        self.assertEqual(meshio.read(path("grid", "_s4r.inp"), file_format="abaqus").points.shape[1], 3)

    def test_surface_faces_are_the_boundary(self):
        # Each face listed in a *SURFACE is an edge of the named boundary: S1 = nodes 1-2, ..., S4 = 4-1.
        mesh = meshio.read(path("grid", ".inp"), file_format="abaqus")
        quads = mesh.cells_dict["quad"]
        for name in ("BOTTOM", "RIGHT", "TOP", "BOUNDARY_4"):
            nodes = set(mesh.point_sets[name].tolist())
            faces = 0
            for face in range(4):
                sets = mesh.cell_sets.get(f"{name}_S{face + 1}")
                if sets is None:
                    continue
                for q in np.concatenate(sets):
                    a, b = quads[q][face], quads[q][(face + 1) % 4]
                    self.assertIn(a, nodes)
                    self.assertIn(b, nodes)
                    faces += 1
            self.assertEqual(faces, len(nodes) - 1)

    def test_cpe4_text(self):
        with open(path("grid", "_cpe4.inp")) as f:
            text = f.read()
        self.assertIn("*ELEMENT, TYPE=CPE4, ELSET=DOMAIN\n", text)
        with open(path("grid", ".inp")) as f:
            self.assertEqual(text.replace("CPE4", "CPS4"), f.read())


class MeshioVtu(unittest.TestCase):
    def check(self, name, variant=".vtu"):
        want = EXPECTED[name]
        mesh = meshio.read(path(name, variant))
        self.assertEqual(mesh.points.shape, (want["nodes"], 3))
        self.assertEqual(len(mesh.cells_dict["quad"]), want["quads"])
        for field in ("scaled_jacobian", "min_angle", "max_angle", "aspect_ratio"):
            self.assertEqual(len(mesh.cell_data_dict[field]["quad"]), want["quads"])
        tags = mesh.point_data["boundary_tag"]
        self.assertEqual(tags.dtype, np.int32)
        if want["boundary_tags"] is not None:
            self.assertEqual(tags.tolist(), want["boundary_tags"])
        # Coordinates are exact: the text .msh and the binary .vtu agree bit for bit.
        msh = meshio.read(path(name, ".msh"))
        self.assertTrue(np.array_equal(msh.points, mesh.points))
        self.assertTrue(np.array_equal(msh.cells_dict["quad"], mesh.cells_dict["quad"]))
        # Every array as VTK reads it (VTK seeks by offset, so swapped arrays would show).
        grid = VtkVtu.read_grid(self, path(name, variant))
        for field in ("scaled_jacobian", "min_angle", "max_angle", "aspect_ratio"):
            theirs = VtkVtu.array(grid.GetCellData().GetArray(field))
            np.testing.assert_array_equal(mesh.cell_data_dict[field]["quad"], theirs, err_msg=field)
        np.testing.assert_array_equal(tags, VtkVtu.array(grid.GetPointData().GetArray("boundary_tag")))
        return mesh

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_raw_appended_and_inline_agree(self):
        for name in ("two_quads", "grid"):
            with open(path(name, ".vtu"), "rb") as f:
                self.assertIn(b'<AppendedData encoding="raw">', f.read())
            raw = self.check(name)
            inline = self.check(name, "_inline.vtu")
            for field in ("scaled_jacobian", "min_angle", "max_angle", "aspect_ratio"):
                np.testing.assert_array_equal(raw.cell_data_dict[field]["quad"], inline.cell_data_dict[field]["quad"])

    def test_raw_appended_layouts_that_used_to_collide(self):
        # Rows of 1 to 12 quads: with the arrays in XML order, meshio's offsets collided for 1, 2 and 11.
        for quads in range(1, 13):
            out = path(f"row{quads}", ".vtu")
            subprocess.run([WRITE_SAMPLE, "--row", str(quads), out], check=True)
            mesh = meshio.read(out)
            self.assertEqual(len(mesh.cells_dict["quad"]), quads)
            self.assertEqual(mesh.cells_dict["quad"].tolist(),
                             [[i, i + 1, quads + 2 + i, quads + 1 + i] for i in range(quads)])
            self.assertEqual(mesh.point_data["boundary_tag"].tolist(), [3] * (2 * quads + 2))
            np.testing.assert_array_equal(mesh.cell_data_dict["aspect_ratio"]["quad"], np.ones(quads))


class VtkVtu(unittest.TestCase):
    @staticmethod
    def read_grid(test, file):
        reader = vtk.vtkXMLUnstructuredGridReader()
        errors = []
        reader.AddObserver("ErrorEvent", lambda *args: errors.append(args))
        reader.SetFileName(file)
        reader.Update()
        test.assertEqual(errors, [])
        return reader.GetOutput()

    @staticmethod
    def array(a):
        return np.array([a.GetValue(i) for i in range(a.GetNumberOfTuples())])

    def read(self, name, variant=".vtu"):
        return self.read_grid(self, path(name, variant))

    def vtk_quality(self, grid, measure):
        quality = vtk.vtkMeshQuality()
        quality.SetInputData(grid)
        getattr(quality, "SetQuadQualityMeasureTo" + measure)()
        quality.Update()
        array = quality.GetOutput().GetCellData().GetArray("Quality")
        return np.array([array.GetValue(i) for i in range(array.GetNumberOfTuples())])

    def ours(self, grid, field):
        array = grid.GetCellData().GetArray(field)
        return np.array([array.GetValue(i) for i in range(array.GetNumberOfTuples())])

    def check(self, name, variant=".vtu"):
        want = EXPECTED[name]
        grid = self.read(name, variant)
        self.assertEqual(grid.GetNumberOfPoints(), want["nodes"])
        self.assertEqual(grid.GetNumberOfCells(), want["quads"])
        self.assertEqual({grid.GetCellType(i) for i in range(grid.GetNumberOfCells())}, {vtk.VTK_QUAD})
        for ours, theirs in (("scaled_jacobian", "ScaledJacobian"), ("min_angle", "MinAngle"),
                             ("max_angle", "MaxAngle"), ("aspect_ratio", "EdgeRatio")):
            np.testing.assert_allclose(self.ours(grid, ours), self.vtk_quality(grid, theirs),
                                       rtol=0, atol=1e-9, err_msg=ours)

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_inline(self):
        self.check("two_quads", "_inline.vtu")
        self.check("grid", "_inline.vtu")

    def test_grid_quality_varies(self):
        # Guards the comparison above against a trivially uniform mesh.
        sj = self.ours(self.read("grid"), "scaled_jacobian")
        self.assertGreater(sj.max() - sj.min(), 0.05)


class VtkLegacy(unittest.TestCase):
    def test_grid(self):
        self.check(".vtk")

    def test_grid_binary(self):
        self.check("_b.vtk")

    def check(self, variant):
        want = EXPECTED["grid"]
        reader = vtk.vtkUnstructuredGridReader()
        errors = []
        reader.AddObserver("ErrorEvent", lambda *args: errors.append(args))
        reader.SetFileName(path("grid", variant))
        reader.Update()
        self.assertEqual(errors, [])
        grid = reader.GetOutput()
        self.assertEqual(grid.GetNumberOfPoints(), want["nodes"])
        self.assertEqual(grid.GetNumberOfCells(), want["quads"])
        self.assertEqual({grid.GetCellType(i) for i in range(grid.GetNumberOfCells())}, {vtk.VTK_QUAD})
        quality = vtk.vtkMeshQuality()
        quality.SetInputData(grid)
        quality.SetQuadQualityMeasureToScaledJacobian()
        quality.Update()
        theirs = quality.GetOutput().GetCellData().GetArray("Quality")
        ours = grid.GetCellData().GetArray("scaled_jacobian")
        self.assertIsNotNone(ours)
        np.testing.assert_allclose([ours.GetValue(i) for i in range(want["quads"])],
                                   [theirs.GetValue(i) for i in range(want["quads"])], rtol=0, atol=1e-9)
        self.assertIsNotNone(grid.GetPointData().GetArray("boundary_tag"))
        # Every cell array is read with the reader's defaults.
        cells = grid.GetCellData()
        self.assertEqual(sorted(cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays())),
                         ["aspect_ratio", "max_angle", "min_angle", "scaled_jacobian"])
        for name, measure in (("min_angle", "MinAngle"), ("max_angle", "MaxAngle"), ("aspect_ratio", "EdgeRatio")):
            quality.SetQuadQualityMeasure(getattr(vtk, "VTK_QUALITY_" + {"MinAngle": "MIN_ANGLE", "MaxAngle": "MAX_ANGLE", "EdgeRatio": "EDGE_RATIO"}[measure]))
            quality.Update()
            theirs = quality.GetOutput().GetCellData().GetArray("Quality")
            np.testing.assert_allclose([cells.GetArray(name).GetValue(i) for i in range(want["quads"])],
                                       [theirs.GetValue(i) for i in range(want["quads"])], rtol=0, atol=1e-9,
                                       err_msg=name)


class Png(unittest.TestCase):
    def test_png(self):
        for name in ("two_quads", "grid"):
            with open(path(name, ".png"), "rb") as f:
                data = f.read()
            self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
            self.assertEqual(data[12:16], b"IHDR")
            width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
            self.assertGreater(width, 800)
            self.assertGreater(height, 300)
            reader = vtk.vtkPNGReader()
            reader.SetFileName(path(name, ".png"))
            reader.Update()
            self.assertEqual(reader.GetOutput().GetDimensions()[:2], (width, height))

    def test_labels_change_the_png(self):
        for name in ("two_quads", "grid"):
            with open(path(name, ".png"), "rb") as a, open(path(name, "_labels.png"), "rb") as b:
                self.assertNotEqual(a.read(), b.read())


class Svg(unittest.TestCase):
    def check(self, name):
        want = EXPECTED[name]
        svg = path(name, ".svg")
        root = ET.parse(svg).getroot()
        ns = "{http://www.w3.org/2000/svg}"
        title = root.find(ns + "text").text
        self.assertTrue(title.startswith(f"{want['quads']} quads, {want['nodes']} nodes, min SJ "), title)
        filled = [p for p in root.iter(ns + "path") if p.get("fill", "none") != "none"]
        self.assertEqual(len(filled), want["quads"])
        png = path(name, ".png")
        subprocess.run(["rsvg-convert", "-o", png, svg], check=True, capture_output=True)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")

    def test_labels(self):
        ns = "{http://www.w3.org/2000/svg}"
        for name, tags in (("two_quads", ["wall", "ends", "leader_5 (leader)"]),
                           ("grid", ["bottom", "right", "top", "boundary_4", "cut (leader)"])):
            svg = path(name, "_labels.svg")
            root = ET.parse(svg).getroot()
            groups = {g.get("class"): g for g in root.iter(ns + "g") if g.get("class")}
            self.assertEqual([t.text for t in groups["tags"].iter(ns + "text")], ["tags"] + tags)
            ids = [int(t.text) for t in groups["node-ids"].iter(ns + "text")]
            self.assertEqual(ids, list(range(1, EXPECTED[name]["nodes"] + 1)))
            png = path(name, "_labels_rsvg.png")
            r = subprocess.run(["rsvg-convert", "-o", png, svg], capture_output=True)
            self.assertEqual((r.returncode, r.stderr), (0, b""))
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    WRITE_SAMPLE = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="quadsplit-readers-") as folder:
        FOLDER = folder
        result = unittest.main(argv=[sys.argv[0], "-v"], exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
