# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Reads the public headers of the resection module and writes, for the pybind11 extension:

  api_generated.inc  C++ tables: per Python function its overloads in cv2's argument order
                     (PyArg_ParseTupleAndKeywords order, number of required arguments, outputs
                     in the order of the returned tuple, whether cv2 adds a UMat variant: any
                     InputArray/OutputArray) and the docstring cv2 would carry;
                     per wrapped struct its Doxygen text and the text of every field.
  __init__.pyi       the type stub of the `resection` package.

The Python signatures follow the rules of OpenCV's own generator (modules/python/src2/gen2.py,
FuncVariant.init_pyproto): inputs without defaults first; "big" outputs (OutputArray[OfArrays])
become optional arguments placed before the first argument with a default (or at the end); every
output (OutputArray, CV_OUT) is returned after `retval`. Docstrings are the Doxygen comments of the
declarations, prefixed with '.   ' per line as cv2 does, overloads separated by blank lines.

Usage: python3 gen_api.py OUT_DIR header.hpp [header.hpp ...]
"""

import os
import re
import sys

# ---- parsing ---------------------------------------------------------------------------------


def split_args(s):
    """Split a C++ argument list at top-level commas."""
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch in "(<{":
            depth += 1
        elif ch in ")>}":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def clean_doc(raw_first, raw_rest):
    """The docstring as OpenCV's hdr_parser keeps it: the rest of the stripped '/**' line, then the
    raw following lines up to '*/', stripped as a whole."""
    doc = raw_first + "\n" + "".join(raw_rest)
    return doc.strip()


class Arg:
    def __init__(self, text):
        self.text = text
        self.out_marker = "CV_OUT" in text
        t = text.replace("CV_OUT", "").strip()
        self.defval = None
        if "=" in t:
            t, self.defval = [x.strip() for x in t.split("=", 1)]
        m = re.match(r"(.*?)([A-Za-z_][A-Za-z_0-9]*)$", t)
        self.ctype = re.sub(r"\s+", " ", m.group(1)).strip()
        self.name = m.group(2)
        base = self.ctype.replace("const", "").replace("&", "").strip()
        self.base = base
        if base == "InputArray":
            self.kind, self.pytype = "in_mat", "Mat"
        elif base == "OutputArray":
            self.kind, self.pytype = "out_mat", "Mat"
        elif base == "OutputArrayOfArrays":
            self.kind, self.pytype = "out_mats", "vector_Mat"
        elif self.out_marker:
            self.kind, self.pytype = "out_value", base
        else:
            self.kind, self.pytype = "in_value", base
        self.is_input = self.kind in ("in_mat", "in_value")
        self.is_big = self.pytype in ("Mat", "vector_Mat")


class Func:
    def __init__(self, name, rettype, args, doc):
        self.name, self.rettype, self.args, self.doc = name, rettype, args, doc
        self.pyargs, self.nrequired, self.outs = self.cv2_signature()

    def cv2_signature(self):
        # gen2.py FuncVariant.init_pyproto, for free functions
        arglist, outarr, outlist = [], [], []
        firstopt = 10**6
        for a in self.args:
            if not a.is_input:
                outlist.append(a.name)
            if (not a.is_input) and a.is_big:
                outarr.append(a.name)
                continue
            if not a.is_input:
                continue
            if a.defval is None:
                arglist.append(a.name)
            else:
                firstopt = min(firstopt, len(arglist))
                if outarr:
                    arglist += outarr
                    outarr = []
                arglist.append(a.name)
        if outarr:
            firstopt = min(firstopt, len(arglist))
            arglist += outarr
        firstopt = min(firstopt, len(arglist))
        if self.rettype != "void":
            outlist = ["retval"] + outlist
        return arglist, firstopt, outlist

    def prototype(self):
        req = ", ".join(self.pyargs[: self.nrequired])
        opt = self.pyargs[self.nrequired:]
        s = "[, ".join([req] + opt) + "]" * len(opt)
        outs = ", ".join(self.outs) if self.outs else "None"
        return "%s(%s) -> %s" % (self.name, s, outs)


class Field:
    def __init__(self, ctype, name, doc):
        self.ctype, self.name, self.doc = ctype, name, doc


class Struct:
    def __init__(self, name, doc):
        self.name, self.doc, self.fields = name, doc, []


class Enum:
    def __init__(self, name, doc):
        self.name, self.doc, self.values = name, doc, []


def comment_text(lines):
    """Text of //! or /** */ comment lines (field and enum value documentation)."""
    out = []
    for l in lines:
        l = l.strip()
        l = re.sub(r"^/\*\*<?|\*/$|^//!<?", "", l).strip()
        if l:
            out.append(l)
    return " ".join(out)


def enum_expression(expr, enums, cur_enum):
    """The value of an enumerator given as an expression of integers and earlier enumerators
    (of this enum or of an earlier one): | & ^ ~ + - << >> and parentheses only."""
    known = {name: value for e in enums + [cur_enum] for name, value, _ in e.values}
    tokens = re.findall(r"[A-Za-z_][A-Za-z_0-9]*|0[xX][0-9a-fA-F]+|\d+|<<|>>|[|&^~+\-()]|\S", expr)
    out = []
    for t in tokens:
        if re.fullmatch(r"[A-Za-z_][A-Za-z_0-9]*", t):
            if t not in known:
                sys.exit("gen_api.py: enumerator expression %r: unknown name %s" % (expr, t))
            out.append(str(known[t]))
        elif re.fullmatch(r"0[xX][0-9a-fA-F]+|\d+|<<|>>|[|&^~+\-()]", t):
            out.append(str(int(t, 0)) if t[0].isdigit() else t)
        else:
            sys.exit("gen_api.py: enumerator expression %r: cannot evaluate %r" % (expr, t))
    return int(eval(" ".join(out), {"__builtins__": {}}, {}))


class HeaderParser:
    """One header, line by line: the docstring and the //! lines waiting for their declaration,
    and the struct or enum being read. Each step takes the lines of one construct."""

    def __init__(self, lines, funcs, structs, enums):
        self.lines, self.n = lines, len(lines)
        self.funcs, self.structs, self.enums = funcs, structs, enums
        self.i = 0
        self.doc = ""
        self.pending = []  # //! lines before a field / value
        self.cur_struct = None
        self.cur_enum = None

    def run(self):
        steps = (self.doc_block, self.doc_line, self.enum_body, self.enum_start, self.struct_start,
                 self.struct_body, self.function)
        while self.i < self.n:
            s = self.lines[self.i].strip()
            if not any(step(s) for step in steps):
                self.other(s)
                self.i += 1

    def doc_block(self, s):
        """A docstring block (hdr_parser: rest of the first stripped line, then raw lines)."""
        if not s.startswith("/**"):
            return False
        first = s[3:]
        if "*/" in first:
            doc_text = first[: first.find("*/")].strip()
        else:
            rest = []
            self.i += 1
            while self.i < self.n and "*/" not in self.lines[self.i]:
                rest.append(self.lines[self.i] + "\n")
                self.i += 1
            last = self.lines[self.i].strip()
            rest.append(last[: last.find("*/")] + "\n")
            doc_text = clean_doc(first, rest)
        self.i += 1
        if self.cur_struct is not None or self.cur_enum is not None:
            self.pending = [" ".join(doc_text.split())]
        else:
            self.doc = doc_text
        return True

    def doc_line(self, s):
        if not s.startswith("//!") or s.startswith("//!<"):
            return False
        if not ("@addtogroup" in s or s.startswith("//! @}") or s == "//!"):
            self.pending.append(s)
        self.i += 1
        return True

    def enum_body(self, s):
        if self.cur_enum is None:
            return False
        if s.startswith("};"):
            self.enums.append(self.cur_enum)
            self.cur_enum = None
            self.pending = []
        else:
            self.enum_value(s)
        self.i += 1
        return True

    def enum_value(self, s):
        m = re.match(r"([A-Z_0-9]+)\s*=\s*([-0-9]+),?\s*(//!<.*)?$", s)
        if m:
            text = comment_text(self.pending + ([m.group(3)] if m.group(3) else []))
            self.cur_enum.values.append((m.group(1), int(m.group(2)), text))
            self.pending = []
            return
        # a value given by an expression of earlier constants, possibly over several lines
        # (INTERIOR_PAPER = INTERIOR_C | INTERIOR_X0 | ...,)
        m = re.match(r"([A-Z_0-9]+)\s*=\s*(.*)$", s)
        if not m:
            return
        name, expr = m.group(1), m.group(2)
        while not expr.rstrip().endswith(",") and self.i + 1 < self.n and \
                not self.lines[self.i + 1].strip().startswith("};"):
            self.i += 1
            expr += " " + self.lines[self.i].strip()
        expr, _, comment = expr.partition("//!<")
        value = enum_expression(expr.strip().rstrip(","), self.enums, self.cur_enum)
        text = comment_text(self.pending + (["//!<" + comment] if comment else []))
        self.cur_enum.values.append((name, value, text))
        self.pending = []

    def enum_start(self, s):
        m = re.match(r"enum\s+([A-Za-z_0-9]+)\s*$", s)
        if not (m and self.i + 1 < self.n and self.lines[self.i + 1].strip() == "{"):
            return False
        self.cur_enum = Enum(m.group(1), comment_text(self.pending) or self.doc)
        self.pending, self.doc = [], ""
        self.i += 2
        return True

    def struct_start(self, s):
        m = re.match(r"struct\s+CV_EXPORTS_W_SIMPLE\s+([A-Za-z_0-9]+)", s)
        if not m:
            return False
        self.cur_struct = Struct(m.group(1), self.doc or comment_text(self.pending))
        self.doc, self.pending = "", []
        self.i += 1
        return True

    def struct_body(self, s):
        if self.cur_struct is None:
            return False
        if s.startswith("};"):
            self.structs.append(self.cur_struct)
            self.cur_struct = None
            self.pending = []
        elif s.startswith("CV_PROP_RW"):
            m = re.match(r"CV_PROP_RW\s+(.+?)\s+([A-Za-z_0-9]+);\s*(//!<.*)?$", s)
            text = comment_text(self.pending + ([m.group(3)] if m.group(3) else []))
            self.cur_struct.fields.append(Field(m.group(1), m.group(2), text))
            self.pending = []
        elif s.startswith("CV_WRAP"):
            self.pending = []
        self.i += 1
        return True

    def function(self, s):
        if not (s.startswith("CV_EXPORTS_W ") or s == "CV_EXPORTS_W" or
                s.startswith("CV_EXPORTS_AS(")):
            return False
        decl = s
        while ";" not in decl:
            self.i += 1
            decl += " " + self.lines[self.i].strip()
        decl = decl[: decl.rfind(";")]
        pyname = None
        m = re.match(r"CV_EXPORTS_AS\(\s*(\w+)\s*\)\s*(.*)$", decl)
        if m:  # Python name differs from the C++ one (hdr_parser: CV_EXPORTS_AS = CV_WRAP_AS)
            pyname, decl = m.group(1), "CV_EXPORTS_W " + m.group(2)
        m = re.match(r"CV_EXPORTS_W\s+(.+?)\s*([A-Za-z_0-9]+)\s*\((.*)\)\s*$", decl)
        rettype, name, argtext = m.group(1), m.group(2), m.group(3)
        args = [Arg(a) for a in split_args(argtext)]
        self.funcs.append(Func(pyname or name, rettype.strip(), args, self.doc))
        self.doc, self.pending = "", []
        self.i += 1
        return True

    def other(self, s):
        """Any other code line ends a docstring (not namespace or closing braces) and //! lines."""
        if s and not s.startswith("//") and not s.startswith("#"):
            if not s.startswith("namespace") and not s.startswith("}"):
                self.doc = ""
            self.pending = []


def parse_header(path, funcs, structs, enums):
    HeaderParser(open(path, encoding="utf-8").read().split("\n"), funcs, structs, enums).run()


# ---- C++ output --------------------------------------------------------------------------------


def cstr(s):
    s = s.replace("\\", "\\\\").replace("\n", "\\n").replace('"', '\\"')
    return '"' + s.encode("ascii", errors="xmlcharrefreplace").decode() + '"'


def cv2_docstring(variants):
    protos, docs = [], []
    for v in variants:
        p = v.prototype()
        if p not in protos:
            protos.append(p)
            docs.append(v.doc)
    full = ""
    for p, d in zip(protos, docs):
        full += p + "\n" + "\n".join(".   " + line for line in d.split("\n")) + "\n\n\n\n"
    return full.strip()


def write_cpp(path, funcs, structs, enums):
    byname = {}
    for f in funcs:
        byname.setdefault(f.name, []).append(f)
    out = ["// Generated by python/gen_api.py from the module's public headers. Do not edit.", ""]
    out.append("static const ApiFunction kApiFunctions[] = {")
    for name, variants in byname.items():
        vs = []
        for k, v in enumerate(variants):
            args = ", ".join(cstr(a) for a in v.pyargs)
            outs = ", ".join(cstr(o) for o in v.outs)
            umat = "true" if any(a.pytype in ("Mat", "vector_Mat") for a in v.args) else "false"
            vs.append("        {%d, {%s}, %d, {%s}, %s}" % (k, args, v.nrequired, outs, umat))
        out.append("    {%s,\n     %s,\n     {\n%s}}," % (cstr(name), cstr(cv2_docstring(variants)),
                                                      ",\n".join(vs)))
    out.append("};")
    out.append("")
    out.append("static const ApiStruct kApiStructs[] = {")
    for s in structs:
        fields = ",\n".join("        {%s, %s}" % (cstr(f.name), cstr(f.doc)) for f in s.fields)
        out.append("    {%s, %s, {\n%s}}," % (cstr(s.name), cstr(s.doc), fields))
    out.append("};")
    out.append("")
    out.append("static const ApiEnumValue kApiEnumValues[] = {")
    for e in enums:
        for name, value, _ in e.values:
            out.append("    {%s, %s, %d}," % (cstr(e.name), cstr(name), value))
    out.append("};")
    open(path, "w", encoding="ascii").write("\n".join(out) + "\n")


# ---- stub output -------------------------------------------------------------------------------

IN_TYPES = {
    "InputArray": "_InputArray",
    "double": "float",
    "int": "int",
    "bool": "bool",
    "int64": "int",
    "Point2d": "_Point2d",
    "Size": "tuple[int, int]",
    "Vec2d": "_Vec",
    "Vec3d": "_Vec",
    "Vec4d": "_Vec",
    "Matx33d": "numpy.ndarray",
    "String": "str",
    "std::vector<String>": "typing.Sequence[str]",
}
FIELD_TYPES = {
    "double": "float",
    "int": "int",
    "bool": "bool",
    "int64": "int",
    "Size": "tuple[int, int]",
    "Point2d": "tuple[float, float]",
    "Vec2d": "tuple[float, float]",
    "Vec2i": "tuple[int, int]",
    "Vec3i": "tuple[int, int, int]",
    "Vec3d": "tuple[float, float, float]",
    "Vec4d": "tuple[float, float, float, float]",
    "Matx33d": "numpy.ndarray",
    "std::string": "str",
    "std::vector<double>": "numpy.ndarray | tuple[()]",
    "std::vector<int>": "numpy.ndarray | tuple[()]",
    "std::vector<std::string>": "tuple[str, ...]",
}
RET_TYPES = {
    "int": "int",
    "bool": "bool",
    "double": "float",
    "Matx33d": "numpy.ndarray",
    "Vec4d": "tuple[float, float, float, float]",
}


def pytype_in(a, structs):
    b = a.base
    if b in structs:
        return b
    m = re.match(r"std::vector<(\w+)>", b)
    if m and m.group(1) in structs:
        return "typing.Sequence[%s]" % m.group(1)
    return IN_TYPES.get(b, "typing.Any")


def pytype_out(a, structs):
    b = a.base
    if a.kind == "out_mat":
        return "numpy.ndarray | None"
    if a.kind == "out_mats":
        return "tuple[numpy.ndarray, ...]"
    if b == "Mat":  # CV_OUT Mat&
        return "numpy.ndarray | None"
    if b == "std::vector<String>":
        return "tuple[str, ...]"
    if b in RET_TYPES:
        return RET_TYPES[b]
    if b in FIELD_TYPES:
        return FIELD_TYPES[b]
    m = re.match(r"std::vector<(\w+)>", b)
    if m and m.group(1) in structs:
        return "tuple[%s, ...]" % m.group(1)
    if b in structs:
        return b
    return "typing.Any"


def field_type(ctype, structs):
    m = re.match(r"std::vector<(\w+)>", ctype)
    if m and m.group(1) in structs:
        return "tuple[%s, ...]" % m.group(1)
    return FIELD_TYPES.get(ctype, "typing.Any")


def write_pyi(path, funcs, structs, enums, version):
    snames = {s.name for s in structs}
    byname = {}
    for f in funcs:
        byname.setdefault(f.name, []).append(f)
    o = ['"""Type stub of the `resection` package (generated by python/gen_api.py from the C++ headers)."""',
         "", "import typing", "", "import numpy", "",
         "_InputArray = typing.Union[numpy.ndarray, tuple[float, ...], float, None]",
         "_OutputArray = typing.Union[numpy.ndarray, None]",
         "_Point2d = typing.Sequence[float]",
         "_Vec = typing.Union[numpy.ndarray, tuple[float, ...]]", "",
         "__version__: str", "",
         "class error(Exception):",
         "    code: int", "    msg: str", "    err: str", "    func: str", "    file: str", "    line: int", "",
         "def cpp_build_info() -> dict[str, str]: ...", ""]
    for e in enums:
        for name, value, _ in e.values:
            o.append("%s: int  # %s.%s = %d" % (name, e.name, name, value))
    o.append("")
    for s in structs:
        o.append("class %s:" % s.name)
        o.append('    """%s"""' % s.doc.replace('"""', "'''").replace("\\", "\\\\"))
        o.append("    def __init__(self) -> None: ...")
        for f in s.fields:
            o.append("    %s: %s" % (f.name, field_type(f.ctype, snames)))
        o.append("")
    for name, variants in byname.items():
        for v in variants:
            params = []
            amap = {a.name: a for a in v.args}
            for k, pa in enumerate(v.pyargs):
                a = amap[pa]
                if a.is_input:
                    t = pytype_in(a, snames)
                elif a.kind == "out_mats":
                    t = "typing.Sequence[numpy.ndarray] | None"
                else:
                    t = "_OutputArray"
                params.append("%s: %s%s" % (pa, t, " = ..." if k >= v.nrequired else ""))
            outs = []
            for oname in v.outs:
                if oname == "retval":
                    rt = v.rettype
                    outs.append(snames and rt in snames and rt or RET_TYPES.get(rt, "typing.Any"))
                else:
                    outs.append(pytype_out(amap[oname], snames))
            ret = "None" if not outs else (outs[0] if len(outs) == 1 else "tuple[%s]" % ", ".join(outs))
            if len(variants) > 1:
                o.append("@typing.overload")
            o.append("def %s(%s) -> %s:" % (name, ", ".join(params), ret))
            first = v.doc.split("\n")[0].replace("@brief ", "").replace('"""', "'''").replace("\\", "\\\\")
            o.append('    """%s"""' % (v.prototype() + "\n\n    " + first))
            o.append("    ...")
            o.append("")
    open(path, "w", encoding="utf-8").write("\n".join(o) + "\n")


def main():
    outdir = sys.argv[1]
    headers = sys.argv[2:]
    funcs, structs, enums = [], [], []
    for h in headers:
        parse_header(h, funcs, structs, enums)
    if not funcs or not structs:
        sys.exit("gen_api.py: nothing found in " + " ".join(headers))
    os.makedirs(outdir, exist_ok=True)
    write_cpp(os.path.join(outdir, "api_generated.inc"), funcs, structs, enums)
    write_pyi(os.path.join(outdir, "__init__.pyi"), funcs, structs, enums, "")


if __name__ == "__main__":
    main()
