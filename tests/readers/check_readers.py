#!/usr/bin/python3
"""Reads quadsplit's .msh, .vtu and .svg output with real third-party readers.

Usage: check_readers.py WRITE_SAMPLE_EXECUTABLE

The executable writes the sample meshes of tests/sample_meshes.hpp (two_quads
and a warped 20x10 grid) into a temporary folder; this script then checks
them with gmsh's Python API, meshio, VTK and rsvg-convert.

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
    },
    "grid": {
        "nodes": 21 * 11,
        "quads": 200,
        "curves": {"bottom": 20, "right": 10, "top": 20, "boundary_4": 10, "cut": 10},
        "boundary_tags": None,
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

    def check(self, name):
        want = EXPECTED[name]
        gmsh.open(path(name, ".msh"))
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


class MeshioMsh(unittest.TestCase):
    def check(self, name):
        want = EXPECTED[name]
        mesh = meshio.read(path(name, ".msh"))
        self.assertEqual(len(mesh.points), want["nodes"])
        self.assertEqual(len(mesh.cells_dict["quad"]), want["quads"])
        self.assertEqual(len(mesh.cells_dict["line"]), sum(want["curves"].values()))
        self.assertEqual(set(mesh.field_data), set(want["curves"]) | {"domain"})

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")


class MeshioVtu(unittest.TestCase):
    def check(self, name):
        want = EXPECTED[name]
        mesh = meshio.read(path(name, ".vtu"))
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

    def test_two_quads(self):
        self.check("two_quads")

    def test_grid(self):
        self.check("grid")


class VtkVtu(unittest.TestCase):
    def read(self, name):
        reader = vtk.vtkXMLUnstructuredGridReader()
        errors = []
        reader.AddObserver("ErrorEvent", lambda *args: errors.append(args))
        reader.SetFileName(path(name, ".vtu"))
        reader.Update()
        self.assertEqual(errors, [])
        return reader.GetOutput()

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

    def check(self, name):
        want = EXPECTED[name]
        grid = self.read(name)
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

    def test_grid_quality_varies(self):
        # Guards the comparison above against a trivially uniform mesh.
        sj = self.ours(self.read("grid"), "scaled_jacobian")
        self.assertGreater(sj.max() - sj.min(), 0.05)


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


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    WRITE_SAMPLE = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="quadsplit-readers-") as folder:
        FOLDER = folder
        result = unittest.main(argv=[sys.argv[0], "-v"], exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
