#!/usr/bin/env python3
"""Writes src/nlp/generated/*.hpp from codegen/model.py.

    python3 codegen/generate.py              regenerate in place
    python3 codegen/generate.py --check      regenerate into a temporary folder, print a
                                             diff and exit 1 if the committed files differ
    python3 codegen/generate.py --out DIR    write into DIR instead

Each kernel becomes a struct that carries its own dimensions and sparsity (constexpr
row/column arrays), the names of its local and parameter tuples' entries (kLocal<name>,
kParam<name>) and three straight-line functions from sympy.cse: the outputs, the Jacobian's
structural nonzeros, and the lower triangle of sum_i lambda_i Hess(output_i). kernel_list.hpp
lists every kernel by kind (defect, objective term) for code that iterates over them.
"""

import argparse
import difflib
import os
import sys
import tempfile

import sympy as sp
from sympy.printing.cxx import CXX11CodePrinter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import model  # noqa: E402

REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_OUT = os.path.join(REPO_ROOT, "src", "nlp", "generated")
KERNEL_LIST_STEM = "kernel_list"
BANNER = [
    "// GENERATED FILE - DO NOT EDIT. From codegen/model.py by codegen/generate.py.",
    "// Regenerate: cmake --build build --target codegen    Verify: ctest -R codegen_up_to_date",
]


class KernelPrinter(CXX11CodePrinter):
    """C++ with small integer powers as products and no std::pow for sqrt or reciprocals."""

    def _print_Pow(self, expr):
        base, exponent = expr.as_base_exp()
        if exponent.is_Integer and 0 < int(exponent) <= 4:
            factor = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"])
            product = "*".join([factor] * int(exponent))
            return product if int(exponent) == 1 else "(" + product + ")"
        if exponent.is_Integer and -4 <= int(exponent) < 0:
            factor = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"])
            return "(1.0/(" + "*".join([factor] * -int(exponent)) + "))"
        if exponent == sp.Rational(1, 2):
            return "std::sqrt(%s)" % self._print(base)
        if exponent == -sp.Rational(1, 2):
            return "(1.0/std::sqrt(%s))" % self._print(base)
        if exponent == sp.Rational(3, 2):
            return "((%s)*std::sqrt(%s))" % (self._print(base), self._print(base))
        if exponent == -sp.Rational(3, 2):
            return "(1.0/((%s)*std::sqrt(%s)))" % (self._print(base), self._print(base))
        return super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return "%s.0/%s.0" % (expr.p, expr.q)

    def _print_Float(self, expr):
        return repr(float(expr))


def _straight_line(exprs, substitutions, out_name, printer):
    """Lines of C++ assigning out_name[i] = exprs[i] through shared temporaries."""
    exprs = [e.xreplace(substitutions) for e in exprs]
    temporaries, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations="basic")
    lines = ["  const double %s = %s;" % (t, printer.doprint(v)) for t, v in temporaries]
    lines += ["  %s[%d] = %s;" % (out_name, i, printer.doprint(e)) for i, e in enumerate(reduced)]
    return lines


def _derive(kernel):
    jac_entries = []  # (row, col, expr)
    for row, output in enumerate(kernel.outputs):
        for col, var in enumerate(kernel.variables):
            d = sp.diff(output, var)
            if d != 0:
                jac_entries.append((row, col, d))
    multipliers = [sp.Symbol("lambda_%d" % i, real=True) for i in range(len(kernel.outputs))]
    hess_entries = []  # lower triangle, row-major: (row, col, expr)
    for r, var_r in enumerate(kernel.variables):
        for c in range(r + 1):
            var_c = kernel.variables[c]
            total = 0
            for lam, output in zip(multipliers, kernel.outputs):
                second = sp.diff(output, var_r, var_c)
                if second != 0:
                    total += lam * second
            if total != 0:
                hess_entries.append((r, c, total))
    return jac_entries, multipliers, hess_entries


def _int_array(values):
    return "{" + ", ".join(str(v) for v in values) + "}"


def _constant_names(symbols, prefix, kernel):
    """`static constexpr int kLocalNorth0 = 0;` lines: each tuple entry by its model name."""
    names = []
    for symbol in symbols:
        base, _, uav = str(symbol).partition(model.UAV_SUFFIX)
        stem = model.CONSTANT_NAMES.get(base)
        if stem is not None and uav:
            stem += "Uav" + uav
        if stem is None:
            raise SystemExit("%s: symbol %s has no entry in model.CONSTANT_NAMES" % (kernel.name, symbol))
        names.append(prefix + stem)
    if len(set(names)) != len(names):
        raise SystemExit("%s: two %s entries share a name: %s" % (kernel.name, prefix, names))
    return ["  static constexpr int %s = %d;" % (name, i) for i, name in enumerate(names)]


def _uav_stride(kernel):
    """A team kernel's kNumUavs and kUavStride: UAV u's locals are UAV 0's moved by u * stride."""
    suffixes = [str(v).partition(model.UAV_SUFFIX)[2] for v in kernel.variables]
    if not any(suffixes):
        return []
    stride = suffixes.index("1")
    return ["  static constexpr int kNumUavs = %d;" % (max(int(s) for s in suffixes if s) + 1),
            "  static constexpr int kUavStride = %d;" % stride]


def _check_kind(kernel):
    if kernel.kind not in (model.DEFECT, model.OBJECTIVE, model.PATH):
        raise SystemExit("%s: kind %r is not defect, objective or path" % (kernel.name, kernel.kind))
    if kernel.kind == model.OBJECTIVE and len(kernel.outputs) != 1:
        raise SystemExit("%s: an objective term has one output, not %d" % (kernel.name, len(kernel.outputs)))


def _emit_kernel(kernel, printer):
    _check_kind(kernel)
    jac_entries, multipliers, hess_entries = _derive(kernel)
    subs = {v: sp.Symbol("z[%d]" % i) for i, v in enumerate(kernel.variables)}
    subs.update({p: sp.Symbol("p[%d]" % i) for i, p in enumerate(kernel.parameters)})
    subs.update({m: sp.Symbol("lambda[%d]" % i) for i, m in enumerate(multipliers)})
    name = kernel.name
    z_doc = " ".join(str(v) for v in kernel.variables)
    p_doc = " ".join(str(p) for p in kernel.parameters)
    out = []
    out.append("// %s" % kernel.doc)
    out.append("struct %s {" % name)
    out.append("  // locals z: [%s]" % z_doc)
    out.append("  // params p: [%s]" % p_doc)
    out.append("  static constexpr const char* kName = \"%s\";" % name)
    out.append("  static constexpr int kNumVars = %d;" % len(kernel.variables))
    out.append("  static constexpr int kNumParams = %d;" % len(kernel.parameters))
    out.append("  static constexpr int kNumRows = %d;" % len(kernel.outputs))
    out.append("  static constexpr int kJacNnz = %d;" % len(jac_entries))
    out.append("  static constexpr int kHessNnz = %d;" % len(hess_entries))
    out.append("  static constexpr std::array<int, kJacNnz> kJacRow%s;" % _int_array(e[0] for e in jac_entries))
    out.append("  static constexpr std::array<int, kJacNnz> kJacCol%s;" % _int_array(e[1] for e in jac_entries))
    out.append("  static constexpr std::array<int, kHessNnz> kHessRow%s;" % _int_array(e[0] for e in hess_entries))
    out.append("  static constexpr std::array<int, kHessNnz> kHessCol%s;" % _int_array(e[1] for e in hess_entries))
    out.append("  // Entries by name: z[kLocal...], p[kParam...].")
    out.extend(_constant_names(kernel.variables, "kLocal", kernel))
    out.extend(_constant_names(kernel.parameters, "kParam", kernel))
    out.extend(_uav_stride(kernel))
    out.append("  static void eval(const double* z, const double* p, double* out);")
    out.append("  static void eval_jac(const double* z, const double* p, double* jac_nz);")
    out.append("  static void eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz);")
    out.append("};")
    out.append("")
    unused_lambda = "" if hess_entries else "  (void)lambda;\n"
    for signature, exprs, target in [
        ("inline void %s::eval(const double* z, const double* p, double* out) {" % name,
         kernel.outputs, "out"),
        ("inline void %s::eval_jac(const double* z, const double* p, double* jac_nz) {" % name,
         [e[2] for e in jac_entries], "jac_nz"),
        ("inline void %s::eval_hess(const double* z, const double* p, const double* lambda, double* hess_nz) {" % name,
         [e[2] for e in hess_entries], "hess_nz"),
    ]:
        out.append(signature)
        out.append("  (void)z;")
        out.append("  (void)p;")
        if target == "hess_nz" and unused_lambda:
            out.append(unused_lambda.rstrip("\n"))
        if target != "out" and not exprs:
            out.append("  (void)%s;" % target)
        out.extend(_straight_line(exprs, subs, target, printer))
        out.append("}")
        out.append("")
    return out


def render_header(stem, kernels):
    printer = KernelPrinter()
    lines = BANNER + [
        "#pragma once",
        "",
        "#include <array>",
        "#include <cmath>",
        "",
        "namespace iceplan::generated {",
        "",
    ]
    for kernel in kernels:
        lines.extend(_emit_kernel(kernel, printer))
    lines.append("}  // namespace iceplan::generated")
    return "\n".join(lines) + "\n"


def render_kernel_list(groups):
    """kernel_list.hpp: every kernel as a type list, whole and by kind."""
    kernels = [kernel for _, group in groups for kernel in group]

    def type_list(kind=None):
        names = [k.name for k in kernels if kind is None or k.kind == kind]
        return "KernelList<%s>" % ", ".join(names)

    lines = BANNER + ["#pragma once", ""]
    lines += ['#include "nlp/generated/%s.hpp"' % stem for stem, _ in groups]
    lines += [
        "",
        "namespace iceplan::generated {",
        "",
        "// Kernel types to iterate over at compile time (fold expressions, typed tests).",
        "template <class... Kernels>",
        "struct KernelList {};",
        "",
        "// Every kernel of codegen/model.py.",
        "using AllKernels = %s;" % type_list(),
        "// Kernels whose rows are constraints g = 0 of one segment.",
        "using DefectKernels = %s;" % type_list(model.DEFECT),
        "// Kernels whose rows are inequality constraints at one node or segment midpoint.",
        "using PathKernels = %s;" % type_list(model.PATH),
        "// Kernels of one row: a term summed into the objective.",
        "using ObjectiveKernels = %s;" % type_list(model.OBJECTIVE),
        "",
        "}  // namespace iceplan::generated",
    ]
    return "\n".join(lines) + "\n"


def _write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
    return path


def write_all(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    groups = model.all_kernels()
    written = [_write(os.path.join(out_dir, stem + ".hpp"), render_header(stem, kernels))
               for stem, kernels in groups]
    written.append(_write(os.path.join(out_dir, KERNEL_LIST_STEM + ".hpp"), render_kernel_list(groups)))
    return written


def check(committed_dir):
    with tempfile.TemporaryDirectory() as tmp:
        fresh = write_all(tmp)
        stale = False
        for path in fresh:
            name = os.path.basename(path)
            committed = os.path.join(committed_dir, name)
            new_text = open(path).read().splitlines(keepends=True)
            old_text = open(committed).read().splitlines(keepends=True) if os.path.exists(committed) else []
            if new_text != old_text:
                stale = True
                sys.stdout.writelines(difflib.unified_diff(
                    old_text, new_text, "committed/" + name, "regenerated/" + name))
        if stale:
            print("src/nlp/generated/ is stale: run `python3 codegen/generate.py` and commit the result.")
            return 1
        print("src/nlp/generated/ is up to date (%d files)." % len(fresh))
        return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="verify the committed files are current")
    parser.add_argument("--out", default=DEFAULT_OUT, help="output folder (default src/nlp/generated)")
    args = parser.parse_args()
    if args.check:
        return check(args.out)
    for path in write_all(args.out):
        print("wrote", os.path.relpath(path, REPO_ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
