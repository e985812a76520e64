# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Cross-check of the standalone bindings against OpenCV's own generator (opt-in, needs an OpenCV
build with this module, e.g. scripts/build-opencv-with-resection.sh): every function's docstring
(signature lines + Doxygen text) and its number of variants (overloads x Mat/UMat) must be equal.

Usage: python3 compare_with_cv2_generator.py <opencv-build>/modules/python_bindings_generator \
           <build>/python/generated/api_generated.inc
Exit status 1 on any difference."""
import re, sys

gen_dir, inc = sys.argv[1], sys.argv[2]
mods = open(gen_dir + "/pyopencv_generated_modules_content.h").read()
start = mods.index("static PyMethodDef methods_resection[]")
ref_doc = dict(re.findall(r'\{"(\w+)", CV_PY_FN_WITH_KW_\(\w+, 0\), "((?:[^"\\]|\\.)*)"\}', mods[start:mods.index("};", start)]))
funcs = open(gen_dir + "/pyopencv_generated_funcs.h").read()
ref_var = {}
for m in re.finditer(r"static PyObject\* pyopencv_cv_resection_(\w+)\(PyObject\* , PyObject\* py_args, PyObject\* kw\)\n\{(.*?)\n\}\n", funcs, re.S):
    n = re.search(r"pyPrepareArgumentConversionErrorsStorage\((\d+)\)", m.group(2))
    ref_var[m.group(1)] = int(n.group(1)) if n else 1
mine_doc, mine_var = {}, {}
for m in re.finditer(r'\{"(\w+)",\n     "((?:[^"\\]|\\.)*)",\n     \{\n(.*?)\}\},', open(inc).read(), re.S):
    mine_doc[m.group(1)] = m.group(2)
    mine_var[m.group(1)] = sum(2 if v == "true" else 1 for v in re.findall(r", (true|false)\}", m.group(3)))
bad = [k for k in sorted(set(ref_doc) | set(mine_doc)) if ref_doc.get(k) != mine_doc.get(k) or ref_var.get(k) != mine_var.get(k)]
for k in bad:
    print("differs:", k, "variants cv2 %s / resection %s" % (ref_var.get(k), mine_var.get(k)))
print("%d functions compared, %d differ" % (len(ref_doc), len(bad)))
sys.exit(1 if bad or not ref_doc else 0)
