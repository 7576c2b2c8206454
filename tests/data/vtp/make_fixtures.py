#!/usr/bin/env python3
"""Writes the .vtp fixtures of tests/fem/io/vtp_reader_test.cpp with VTK's own XML writer
(Debian package python3-vtk9; run with /usr/bin/python3). One small PolyData in every
encoding the reader supports: 5 points, a quad 0-1-2-3 and a triangle 1-4-2, a line 2-3 and
a polyline 0-3-2; point data "annulus" (Int32: 0 0 2 1 0, an ordered pair 3, 2) and
"papillary" (Float64, non-zero at point 4); cell data "leaflet" (Int32 per cell)."""
import os
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))


def polydata():
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0.25), (2, 0, -0.5)]:
        points.InsertNextPoint(*p)
    lines = vtk.vtkCellArray()
    lines.InsertNextCell(2, [2, 3])
    lines.InsertNextCell(3, [0, 3, 2])
    polys = vtk.vtkCellArray()
    polys.InsertNextCell(4, [0, 1, 2, 3])
    polys.InsertNextCell(3, [1, 4, 2])
    data = vtk.vtkPolyData()
    data.SetPoints(points)
    data.SetLines(lines)
    data.SetPolys(polys)
    annulus = vtk.vtkIntArray()
    annulus.SetName("annulus")
    for v in [0, 0, 2, 1, 0]:
        annulus.InsertNextValue(v)
    papillary = vtk.vtkDoubleArray()
    papillary.SetName("papillary")
    for v in [0, 0, 0, 0, 0.5]:
        papillary.InsertNextValue(v)
    normals = vtk.vtkFloatArray()
    normals.SetName("Normals")
    normals.SetNumberOfComponents(3)
    for _ in range(5):
        normals.InsertNextTuple3(0, 0, 1)
    data.GetPointData().AddArray(annulus)
    data.GetPointData().AddArray(papillary)
    data.GetPointData().AddArray(normals)
    leaflet = vtk.vtkIntArray()
    leaflet.SetName("leaflet")
    for v in [7, 7, 1, 2]:  # lines first, then polys (VTK cell order)
        leaflet.InsertNextValue(v)
    data.GetCellData().AddArray(leaflet)
    return data


def write(name, mode, compress=False, header64=False, encode=False, big_endian=False):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(HERE, name))
    writer.SetInputData(polydata())
    {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
     "appended": writer.SetDataModeToAppended}[mode]()
    if compress:
        writer.SetCompressorTypeToZLib()
    else:
        writer.SetCompressorTypeToNone()
    if header64:
        writer.SetHeaderTypeToUInt64()
    if mode == "appended":
        writer.SetEncodeAppendedData(1 if encode else 0)
    if big_endian:
        writer.SetByteOrderToBigEndian()
    writer.Write()


write("ascii.vtp", "ascii")
write("binary.vtp", "binary")
write("binary_zlib.vtp", "binary", compress=True)
write("appended_raw.vtp", "appended")
write("appended_raw_zlib_uint64.vtp", "appended", compress=True, header64=True)
write("appended_raw_big_endian.vtp", "appended", big_endian=True)
write("appended_base64.vtp", "appended", encode=True)
write("appended_base64_zlib.vtp", "appended", compress=True, encode=True)
