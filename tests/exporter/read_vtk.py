#!/usr/bin/python3
"""Reads .vtu files, or a .pvd and every .vtu it lists, with VTK's own XML reader (python3-vtk9) and
prints what VTK saw as JSON on stdout: per file the point and cell counts, the arrays (components,
tuples, range) and, with --values, the points and the point arrays in full.

A bad file is reported by VTK through an error event, not a return code: an observer on the reader
and a file output window catch every error and warning; any of them makes the exit code 1.

Usage: /usr/bin/python3 read_vtk.py [--values] FILE.pvd|FILE.vtu ...
"""
import json
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

import vtk


def main(argv):
    values = "--values" in argv
    files = [a for a in argv if a != "--values"]
    log = tempfile.NamedTemporaryFile(suffix=".log", delete=False)
    log.close()
    window = vtk.vtkFileOutputWindow()
    window.SetFileName(log.name)
    vtk.vtkOutputWindow.SetInstance(window)
    errors = []
    out = {"files": []}

    def read_vtu(path, time=None):
        reader = vtk.vtkXMLUnstructuredGridReader()
        seen = []
        reader.AddObserver("ErrorEvent", lambda obj, ev: seen.append("error event"))
        reader.AddObserver("WarningEvent", lambda obj, ev: seen.append("warning event"))
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        if seen:
            errors.append("%s: VTK reported %s" % (path, ", ".join(seen)))
        entry = {"file": path, "time": time, "points": grid.GetNumberOfPoints(), "cells": grid.GetNumberOfCells(),
                 "point_data": {}, "cell_data": {}, "field_data": {}}
        for kind, data in (("point_data", grid.GetPointData()), ("cell_data", grid.GetCellData())):
            for i in range(data.GetNumberOfArrays()):
                a = data.GetArray(i)
                rng = [a.GetRange(-1)[0], a.GetRange(-1)[1]] if a.GetNumberOfTuples() else [0, 0]
                info = {"components": a.GetNumberOfComponents(), "tuples": a.GetNumberOfTuples(), "range": rng}
                if values and kind == "point_data":
                    info["values"] = [list(a.GetTuple(t)) for t in range(a.GetNumberOfTuples())]
                entry[kind][a.GetName()] = info
        fd = grid.GetFieldData()
        for i in range(fd.GetNumberOfArrays()):
            a = fd.GetArray(i)
            entry["field_data"][a.GetName()] = a.GetTuple1(0)
        if values and grid.GetPoints() is not None:
            entry["xyz"] = [list(grid.GetPoint(p)) for p in range(grid.GetNumberOfPoints())]
        if grid.GetNumberOfCells():
            types = set(grid.GetCellType(c) for c in range(grid.GetNumberOfCells()))
            entry["cell_types"] = sorted(types)
            if values:  # a checksum of the connectivity: sum over cells c and corners k of (c % 7 + 1) (k + 1) id
                ids = vtk.vtkIdList()
                total = 0
                for c in range(grid.GetNumberOfCells()):
                    grid.GetCellPoints(c, ids)
                    total += (c % 7 + 1) * sum((k + 1) * ids.GetId(k) for k in range(ids.GetNumberOfIds()))
                entry["connectivity_checksum"] = total
        out["files"].append(entry)

    for f in files:
        if f.endswith(".pvd"):
            try:
                root = ET.parse(f).getroot()
            except ET.ParseError as e:
                errors.append("%s: not XML: %s" % (f, e))
                continue
            sets = root.findall("./Collection/DataSet")
            if not sets:
                errors.append("%s: lists no DataSet" % f)
            for ds in sets:
                path = os.path.join(os.path.dirname(f), ds.get("file"))
                if not os.path.exists(path):
                    errors.append("%s: lists %s, which does not exist" % (f, path))
                    continue
                read_vtu(path, float(ds.get("timestep")))
        else:
            read_vtu(f)
    with open(log.name) as lf:
        text = lf.read().strip()
    os.unlink(log.name)
    if text:
        errors.append("VTK output window: " + text[:2000])
    out["errors"] = errors
    json.dump(out, sys.stdout)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
