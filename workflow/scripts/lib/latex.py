"""LaTeX for the report's generated parts: plain text escaped, numbers, units and tables
(lib/report.py builds the report's tables with these)."""
import math
import re

_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
            "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
            "^": r"\textasciicircum{}", "<": r"\textless{}", ">": r"\textgreater{}",
            "|": r"\textbar{}"}


def escape(text):
    """Plain text -> LaTeX text: every character LaTeX treats specially is written out."""
    if text is None or (isinstance(text, float) and math.isnan(text)):
        return ""
    return "".join(_SPECIAL.get(ch, ch) for ch in str(text))


def number(value, digits=3):
    """A number for LaTeX: 2600 -> 2600, 0.002 -> 0.002, 6.1e7 -> $6.1\\times10^{7}$ (math)."""
    if isinstance(value, str):
        return escape(value)
    if isinstance(value, bool):
        return "yes" if value else "no"
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "--"
    if isinstance(value, int) or (isinstance(value, float) and value.is_integer()
                                  and abs(value) < 1e4):
        return str(int(value))
    text = f"{value:.{digits}g}"
    m = re.fullmatch(r"(-?[\d.]+)e([+-])0*(\d+)", text)
    if not m:
        return text
    mant, sign, exp = m.groups()
    exp = ("-" if sign == "-" else "") + exp
    return f"$10^{{{exp}}}$" if mant == "1" else f"${mant}\\times10^{{{exp}}}$"


def number_or_text(value):
    """A table cell that may be a number written as text ('5e-06') or a word ('plate')."""
    try:
        return number(float(value))
    except (TypeError, ValueError):
        return escape(value)


def unit(text):
    """Plain unit text -> LaTeX: 'kg/m^3' -> 'kg/m$^{3}$', 'N m' -> 'N\\,m', '-' -> '--'."""
    text = str(text).strip()
    if text in ("", "-"):
        return "--"
    out, pos = [], 0
    for m in re.finditer(r"\^(-?\d+)", text):
        out.append(escape(text[pos:m.start()]))
        out.append(f"$^{{{m.group(1)}}}$")
        pos = m.end()
    out.append(escape(text[pos:]))
    return "".join(out).replace(" ", r"\,")


def tabular(spec, header, rows):
    lines = [f"\\begin{{tabular}}{{{spec}}}", "\\toprule", " & ".join(header) + r" \\",
             "\\midrule"]
    lines += [" & ".join(r) + r" \\" for r in rows]
    lines += ["\\bottomrule", "\\end{tabular}"]
    return "\n".join(lines) + "\n"


def tabularx(spec, header, rows):
    return tabular(spec, header, rows).replace(
        f"\\begin{{tabular}}{{{spec}}}", f"\\begin{{tabularx}}{{\\linewidth}}{{{spec}}}").replace(
        "\\end{tabular}", "\\end{tabularx}")


def longtable(spec, header, rows, caption_macro, label):
    """A longtable (breaks across pages) whose caption is a macro that report.tex defines."""
    head = " & ".join(header) + r" \\"
    lines = [f"\\begin{{longtable}}{{{spec}}}",
             f"\\caption{{{caption_macro}}}\\label{{{label}}}\\\\", "\\toprule", head,
             "\\midrule", "\\endfirsthead", "\\toprule", head, "\\midrule", "\\endhead",
             "\\bottomrule", "\\endfoot"]
    lines += [" & ".join(r) + r" \\" for r in rows]
    lines += ["\\end{longtable}"]
    return "\n".join(lines) + "\n"


RAGGED = r">{\raggedright\arraybackslash}"
