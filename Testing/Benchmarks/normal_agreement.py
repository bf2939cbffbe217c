#!/usr/bin/env python3
"""Sign agreement of estimated normals with a scan's true ones, for scripts/bench.

usage: normal_agreement.py TRUTH.ply ESTIMATE
  TRUTH.ply  a binary PLY with TrueNormals_0..2 (`consolidate scan`, or `consolidate normals` output)
  ESTIMATE   the same points in the same order with normals: a binary PLY with nx ny nz, or ascii
             "x y z nx ny nz" lines (cgal_normals writes them in the input's order)
Prints the fraction of points whose normal points the same way as the true one (dot > 0).
A zero normal, or a point without a true normal, counts as a disagreement.
Plain Python (no numpy), about a second per million points.
"""
import struct
import sys

PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path, names):
    """The listed vertex properties of a binary little-endian PLY, one tuple per name."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise SystemExit(f"{path}: not a PLY file")
        count, props, in_vertex = 0, [], False
        while True:
            words = f.readline().decode("ascii").split()
            if not words:
                continue
            if words[0] == "format" and words[1] != "binary_little_endian":
                raise SystemExit(f"{path}: {words[1]} PLY is not supported")
            if words[0] == "element":
                in_vertex = words[1] == "vertex"
                if in_vertex:
                    count = int(words[2])
                elif not props:
                    raise SystemExit(f"{path}: the vertex element must come first")
            elif words[0] == "property" and in_vertex:
                if words[1] == "list":
                    raise SystemExit(f"{path}: list properties are not supported")
                props.append((words[2], PLY_TYPES[words[1]]))
            elif words[0] == "end_header":
                break
        record = struct.Struct("<" + "".join(t for _, t in props))
        data = f.read(record.size * count)
    index = {name: i for i, (name, _) in enumerate(props)}
    missing = [n for n in names if n not in index]
    if missing:
        raise SystemExit(f"{path}: no property {', '.join(missing)}")
    rows = record.iter_unpack(data)
    picks = [index[n] for n in names]
    return [tuple(row[i] for i in picks) for row in rows]


def read_normals(path):
    with open(path, "rb") as f:
        is_ply = f.read(3) == b"ply"
    if is_ply:
        return read_ply(path, ["nx", "ny", "nz"])
    normals = []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) >= 6:
                normals.append(tuple(float(v) for v in fields[3:6]))
    return normals


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    truth = read_ply(sys.argv[1], ["TrueNormals_0", "TrueNormals_1", "TrueNormals_2"])
    estimate = read_normals(sys.argv[2])
    if len(truth) != len(estimate) or not truth:
        raise SystemExit(f"point counts differ: {len(truth)} true normals, {len(estimate)} estimated")
    agree = sum(1 for (a, b, c), (x, y, z) in zip(truth, estimate) if a * x + b * y + c * z > 0)
    print(f"{agree / len(truth):.6f}")


if __name__ == "__main__":
    main()
