"""Markdown to a self-contained HTML page, formulas as MathML.

markdown-it-py (CommonMark plus tables) renders both reports, so tables, code and headings come out
the same in the .md and the .html; ``$...$`` formulas become MathML at build time (latex2mathml),
which Chromium and Firefox render natively, so a page needs no network and no script.

    html = pages.html_page(markdown_text, title="weingarten: the report")

Headings get GitHub's anchors (the same links work on GitHub and in the HTML page); ``<!--
contents -->`` in the Markdown is replaced by a table of contents of its sections
(``with_contents``); tables sit in a box of their own that scrolls when a table is wider than the
page; a long formula is split at its top-level relations and spaces so that it wraps inside its
cell.  A formula latex2mathml cannot convert is shown as LaTeX source in an element of class
``tex-failed`` (the browser test counts them: none today).
"""

from __future__ import annotations

import functools
import html
import re

CONTENTS = "<!-- contents -->"
_WIDE = 60  # formulas longer than this many LaTeX characters are split where they may wrap

_CSS = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:1.5em auto;padding:0 1em;
color:#222;line-height:1.45}h1{margin-bottom:.3em}
h2{border-bottom:1px solid #ddd;padding-bottom:.2em;margin-top:1.8em}
.table-wrap{max-width:100%;overflow-x:auto;margin:.8em 0}
table{border-collapse:collapse;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top;
overflow-wrap:break-word}
th{background:#f0f0f0;overflow-wrap:normal}img{max-width:100%;max-height:480px;height:auto}
p>img:not(:only-child){max-width:49.5%}code{font-size:12px}
details{margin:.6em 0;border:1px solid #e2e2e2;border-radius:4px;padding:.2em .6em}
summary{cursor:pointer;font-weight:600;padding:.2em 0}details[open]>summary{margin-bottom:.3em}
math{font-size:1.05em}.formula{display:inline}
.formula>math{display:inline-block;margin-right:.3em}.mtext{margin-right:.3em}
.tex-failed{font-family:ui-monospace,monospace;color:#a00}
nav.contents{background:#f7f7f9;border:1px solid #e2e2e2;border-radius:4px;padding:.4em 1em;
font-size:14px}
nav.contents ul{margin:.2em 0;padding-left:1.2em}
footer{margin-top:3em;font-size:12px;color:#555;border-top:1px solid #ccc;padding-top:.5em}"""


def cell(text) -> str:
    r"""Return plain text for a Markdown table cell.

    One line; pipes, emphasis stars, dollars (no stray formula) and tag openers escaped.

    Parameters
    ----------
    text : object
        The text (``str`` of it).

    Returns
    -------
    str
        The cell's text.

    Examples
    --------
    >>> from weingarten.report.pages import cell
    >>> print(cell("a | b, *c*, $x$ <br>\nnext line"))
    a \| b, \*c\*, \$x\$ &lt;br> next line
    """
    return (
        str(text)
        .replace("\n", " ")
        .replace("|", "\\|")
        .replace("*", "\\*")
        .replace("$", "\\$")
        .replace("<", "&lt;")
    )


def cell_math(tex) -> str:
    r"""Return a formula for a Markdown table cell.

    $...$ on one line with the table's pipes escaped (LaTeX's | comes back inside the formula), or
    nothing.

    Parameters
    ----------
    tex : str or None
        The formula (LaTeX), or None or empty for none.

    Returns
    -------
    str
        ``$tex$``, or the empty string.

    Examples
    --------
    >>> from weingarten.report.pages import cell_math
    >>> print(cell_math("|x| = 1"))
    $\|x\| = 1$
    >>> cell_math(None)
    ''
    """
    return "$" + str(tex).replace("\n", " ").replace("|", "\\|") + "$" if tex else ""


def cell_code(text) -> str:
    r"""Return a code span for a Markdown table cell.

    One line; backticks inside become ' and only the table's pipes are escaped.

    Parameters
    ----------
    text : object
        The code (``str`` of it).

    Returns
    -------
    str
        The code span.

    Examples
    --------
    >>> from weingarten.report.pages import cell_code
    >>> print(cell_code("a | `b`"))
    `a \| 'b'`
    """
    return "`" + str(text).replace("\n", " ").replace("`", "'").replace("|", "\\|") + "`"


def require():
    """Raise at once (before a long run) when the page renderer's packages are missing.

    The packages are markdown-it-py, mdit-py-plugins and latex2mathml (the ``report`` extra).

    Raises
    ------
    ImportError
        When one of them is not installed; the message names the extra to install.

    Examples
    --------
    >>> from weingarten.report.pages import require
    >>> require()  # installed here: nothing happens
    """
    try:
        import latex2mathml  # noqa: F401
        import markdown_it  # noqa: F401
        import mdit_py_plugins  # noqa: F401
    except ImportError as exc:
        raise _missing(exc) from None


def _missing(exc):
    return ImportError(
        "the HTML pages need markdown-it-py, mdit-py-plugins and latex2mathml: "
        "pip install 'weingarten[report]'" + f" ({exc})"
    )


def slug(text: str) -> str:
    """Return GitHub's anchor of a heading.

    Lower case, punctuation dropped (hyphens and underscores kept), spaces to '-'.

    Parameters
    ----------
    text : str
        The heading's text.

    Returns
    -------
    str
        The anchor.

    Examples
    --------
    >>> from weingarten.report.pages import slug
    >>> slug("2. Scenes: (8) & more_x")
    '2-scenes-8--more_x'
    """
    return re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")


def split_formula(tex: str) -> list[str]:
    r"""Return a long formula cut at its top-level relations and spaces.

    The cuts fall before the relations ('=', '<', '\le', '\Leftrightarrow', ...) and after the
    spaces ('\quad', ',\ ', ':\ '): the pieces, each balanced in braces and \left/\right, render one
    after the other and the line may break between them.  A piece still too long is cut before its
    top-level + and - as well.  Short formulas (up to 60 characters) come back whole.

    Parameters
    ----------
    tex : str
        The formula (LaTeX).

    Returns
    -------
    list of str
        The pieces, in order (joined, the formula).

    Examples
    --------
    >>> from weingarten.report.pages import split_formula
    >>> split_formula(r"a + b \le c")
    ['a + b \\le c']
    >>> tex = (r"\sigma^{11} + \sigma^{22} = \frac{2 T}{\kappa_I - \kappa_{II}} \quad"
    ...        r" \text{and}\ P = T^2")
    >>> for piece in split_formula(tex):
    ...     print(piece)
    \sigma^{11} + \sigma^{22}
    = \frac{2 T}{\kappa_I - \kappa_{II}} \quad
     \text{and}\ P
    = T^2
    """
    if len(tex) <= _WIDE:
        return [tex]
    cuts, depth, i = [], 0, 0
    rel = re.compile(
        r"(=|<|>|\\le\b|\\ge\b|\\leq\b|\\geq\b"
        r"|\\Leftrightarrow|\\Rightarrow|\\approx|\\quad|\\qquad"
        r"|,\\ |:\\ |\\;)"
    )
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            m = re.match(r"\\(left|right|begin|end)\b", tex[i:])
            if m:
                depth += 1 if m.group(1) in ("left", "begin") else -1
                i += len(m.group(0))
                continue
            if depth == 0:
                m = rel.match(tex, i)
                if m:
                    cuts.append((i, m.group(0)))
                    i += len(m.group(0))
                    continue
            i += 2
            continue
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        elif depth == 0:
            m = rel.match(tex, i)
            if m:
                cuts.append((i, m.group(0)))
        i += 1
    pieces, start = [], 0
    for pos, tok in cuts:
        # spaces and commas end a piece (kept at its end); relations start the next one
        end = pos + len(tok) if tok.startswith((",", ":", "\\quad", "\\qquad", "\\;")) else pos
        if end > start and tex[start:end].strip():
            pieces.append(tex[start:end])
            start = end
    pieces.append(tex[start:])
    out = []
    for p in pieces:  # still too wide: cut before its top-level + and - as well
        out += _split_sums(p) if len(p) > _WIDE else [p]
    return [p for p in out if p.strip()] or [tex]


def _split_sums(tex: str) -> list[str]:
    r"""Return a piece cut before each + or - outside braces, parentheses and \left..\right.

    Not before a leading sign, nor an exponent's or a subscript's; into parts of at least 20
    characters.
    """
    cuts, depth, i = [], 0, 0
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            m = re.match(r"\\(left|right|begin|end|Big|big|Bigg|bigg)\b[()\[\]]?", tex[i:])
            if m and m.group(1) in ("left", "begin") or (m and m.group(0)[-1:] in "(["):
                depth += 1
            elif m and (m.group(1) in ("right", "end") or m.group(0)[-1:] in ")]"):
                depth -= 1
            i += len(m.group(0)) if m else 2
            continue
        if c in "{(":
            depth += 1
        elif c in "})":
            depth -= 1
        elif (
            c in "+-"
            and depth == 0
            and i > 0
            and tex[:i].strip()
            and tex[:i].rstrip()[-1] not in "^_=(,"
        ):
            cuts.append(i)
        i += 1
    parts, start = [], 0
    for pos in cuts:
        if pos - start >= 20 and len(tex) - pos >= 20:
            parts.append(tex[start:pos])
            start = pos
    return parts + [tex[start:]]


def _text_runs(tex: str) -> list[tuple[bool, str]]:
    r"""Return a formula cut into (is_text, piece).

    The top-level \text{...} groups longer than a few words become plain text (which wraps;
    MathML's mtext does not), the rest stays LaTeX.
    """
    out, i, start = [], 0, 0
    for m in re.finditer(r"\\text\{", tex):
        if m.start() < i:
            continue
        depth, j = 1, m.end()
        while j < len(tex) and depth:
            depth += {"{": 1, "}": -1}.get(tex[j], 0)
            j += 1
        inner = tex[m.end() : j - 1]
        if depth or _depth(tex[: m.start()]) or len(inner) < 24 or "$" in inner:
            continue
        if tex[start : m.start()].strip():
            out.append((False, tex[start : m.start()]))
        out.append((True, _plain(inner)))
        i = start = j
    if tex[start:].strip():
        out.append((False, tex[start:]))
    return out or [(False, tex)]


def _depth(tex: str) -> int:
    r"""Return the brace, \left/\right and \begin/\end depth at the end of tex.

    Escaped braces are ignored.
    """
    t = re.sub(r"\\[{}]", "", tex)
    opened = len(re.findall(r"\\(?:left|begin)\b", t)) - len(re.findall(r"\\(?:right|end)\b", t))
    return t.count("{") - t.count("}") + opened


def _plain(text: str) -> str:
    """Return LaTeX text-mode escapes as the characters they stand for."""
    return re.sub(r"\\([%_&$#{}])", r"\1", text).replace("~", "\u00a0")


def mathml(tex: str, display: bool = False) -> str:
    r"""Return one formula as MathML.

    A span (a div when displayed) of class 'formula' holding one math element per piece of
    :func:`split_formula` (a displayed formula is not split), long \text{...} groups as plain text
    in spans of class 'mtext'; a formula of words only becomes math elements of a few words each,
    so that it wraps.  Where latex2mathml cannot convert it, the LaTeX source in a code element of
    class 'tex-failed'.

    Parameters
    ----------
    tex : str
        The formula (LaTeX).
    display : bool, default False
        A displayed (block) formula rather than an inline one.

    Returns
    -------
    str
        The HTML.

    Raises
    ------
    ImportError
        When latex2mathml is not installed.

    Examples
    --------
    >>> from weingarten.report.pages import mathml
    >>> print(mathml("x^2"))
    <span class='formula' data-tex='x^2'><math display="inline">...<msup>...</math></span>
    >>> print(mathml(r"\frac{"))
    <code class='tex-failed'>\frac{</code>
    """
    try:
        from latex2mathml.converter import convert
    except ImportError as exc:  # pragma: no cover - an install without the extra
        raise _missing(exc) from None
    mode = "block" if display else "inline"
    try:
        parts = []
        for piece in [tex] if display else split_formula(tex):
            for is_text, seg in _text_runs(piece):
                parts.append(
                    f"<span class='mtext'>{html.escape(seg)}</span>"
                    if is_text
                    else convert(seg, display=mode)
                )
        if not any(p.startswith("<math") for p in parts):
            # all words (a statement in prose): mtext in math elements of a few words each, so that
            # it wraps
            words = " ".join(seg for _, seg in _text_runs(tex)).split()
            chunks = [" ".join(words[k : k + 4]) for k in range(0, len(words), 4)] or [tex]
            parts = [
                f"<math display='{mode}'><mtext>{html.escape(c)}</mtext></math>" for c in chunks
            ]
    except Exception:  # latex2mathml raises many kinds; the source is shown instead
        return f"<code class='tex-failed'>{html.escape(tex)}</code>"
    tag = "div" if display else "span"
    body = "".join(parts).replace(
        ' xmlns="http://www.w3.org/1998/Math/MathML"', ""
    )  # HTML5 needs no namespace
    return f"<{tag} class='formula' data-tex='{html.escape(tex, quote=True)}'>" + body + f"</{tag}>"


@functools.lru_cache(maxsize=1)
def _parser():
    try:
        from markdown_it import MarkdownIt
        from mdit_py_plugins.anchors import anchors_plugin
        from mdit_py_plugins.dollarmath import dollarmath_plugin
    except ImportError as exc:  # pragma: no cover - an install without the extra
        raise _missing(exc) from None
    md = MarkdownIt("commonmark", {"html": True}).enable("table")
    md.use(
        dollarmath_plugin,
        allow_space=True,
        allow_digits=True,
        double_inline=False,
        renderer=lambda content, options: mathml(content, bool(options.get("display_mode"))),
    )
    md.use(anchors_plugin, min_level=1, max_level=4, slug_func=slug)
    md.add_render_rule(
        "table_open", lambda self, tokens, idx, options, env: "<div class='table-wrap'><table>\n"
    )
    md.add_render_rule("table_close", lambda self, tokens, idx, options, env: "</table></div>\n")
    return md


def headings(md_text: str) -> list[tuple[int, str, str]]:
    r"""Return the (level, plain text, anchor) of every heading, as the HTML page will have them.

    Parameters
    ----------
    md_text : str
        The Markdown.

    Returns
    -------
    list of tuple
        (level, text, anchor) of each heading, in order.

    Examples
    --------
    >>> from weingarten.report.pages import headings
    >>> headings("# The report\n\n## 2. Scenes\n\ntext\n\n### `catenoid`\n")
    [(1, 'The report', 'the-report'), (2, '2. Scenes', '2-scenes'),
     (3, 'catenoid', 'catenoid')]
    """
    tokens = _parser().parse(md_text)
    out = []
    for k, t in enumerate(tokens):
        if t.type == "heading_open":
            text = "".join(
                c.content for c in tokens[k + 1].children or () if c.type in ("text", "code_inline")
            )
            out.append((int(t.tag[1]), text, t.attrs.get("id", slug(text))))
    return out


def with_contents(md_text: str, levels=(2, 3)) -> str:
    r"""Replace the CONTENTS marker by a table of contents.

    One item per section (level levels[0]) with its subsections (level levels[1]: every scene,
    every errata kind) as links on the same line, in a ``<nav class='contents'>``.

    Parameters
    ----------
    md_text : str
        The Markdown.
    levels : tuple of int, default (2, 3)
        The heading levels of the sections and of their subsections.

    Returns
    -------
    str
        The Markdown with its contents (unchanged without the marker).

    Examples
    --------
    >>> from weingarten.report.pages import CONTENTS, with_contents
    >>> md = f"# Report\n\n{CONTENTS}\n\n## One\n\n### A\n\n### B\n\n## Two\n"
    >>> print(with_contents(md))
    # Report
    <BLANKLINE>
    <nav class='contents'>
    <BLANKLINE>
    **Contents**
    <BLANKLINE>
    - [One](#one): [A](#a), [B](#b)
    - [Two](#two)
    <BLANKLINE>
    </nav>
    <BLANKLINE>
    ## One
    ...
    """
    if CONTENTS not in md_text:
        return md_text
    items = []
    for level, text, anchor in headings(md_text.replace(CONTENTS, "")):
        if level == levels[0]:
            items.append([f"[{text}](#{anchor})", []])
        elif level == levels[1] and items:
            items[-1][1].append(f"[{text}](#{anchor})")
    lines = ["<nav class='contents'>", "", "**Contents**", ""]
    lines += [f"- {head}" + (": " + ", ".join(subs) if subs else "") for head, subs in items]
    lines += ["", "</nav>"]
    return md_text.replace(CONTENTS, "\n".join(lines))


def details(summary: str, body: list[str], open_: bool = False) -> list[str]:
    """Return the Markdown lines of a folded block (HTML <details>, which GitHub renders too).

    The one-line summary stays visible, the body (Markdown: a table, paragraphs) opens on click.

    Parameters
    ----------
    summary : str
        The summary line (plain text, escaped).
    body : list of str
        The body's Markdown lines.
    open_ : bool, default False
        Whether the block starts open.

    Returns
    -------
    list of str
        The lines.

    Examples
    --------
    >>> from weingarten.report.pages import details
    >>> details("3 checks pass", ["| a |", "|---|", "| 1 |"])
    ['<details><summary>3 checks pass</summary>', '', '| a |', '|---|', '| 1 |', '',
     '</details>', '']
    """
    return (
        [f"<details{' open' if open_ else ''}><summary>{html.escape(summary)}</summary>", ""]
        + list(body)
        + ["", "</details>", ""]
    )


def html_page(md_text: str, title: str) -> str:
    r"""Return the whole page: the Markdown rendered, the CSS inline, the environment footer.

    The contents marker is replaced first (:func:`with_contents`); the footer is the Markdown after
    its last horizontal rule, in a <footer id='environment'>.

    Parameters
    ----------
    md_text : str
        The Markdown.
    title : str
        The page's title.

    Returns
    -------
    str
        The HTML page.

    Raises
    ------
    ImportError
        When the renderer's packages are missing (:func:`require`).

    Examples
    --------
    >>> from weingarten.report.pages import html_page
    >>> page = html_page("# T\n\nSome $x^2$.\n\n---\n*Environment:* here.\n", "a title")
    >>> page.startswith("<!DOCTYPE html>"), "<title>a title</title>" in page
    (True, True)
    >>> print(page[page.index("<h1"):])
    <h1 id="t">T</h1>
    <p>Some <span class="math inline"><span class='formula' data-tex='x^2'>...</span></span>.</p>
    <BLANKLINE>
    <footer id='environment'><em>Environment:</em> here.</footer>
    </body></html>
    """
    md_text = with_contents(md_text)
    body, sep, foot = md_text.rpartition("\n---\n")
    if not sep:
        body, foot = md_text, ""
    md = _parser()
    out = [
        f"<!DOCTYPE html><html lang='en'><head><meta "
        f"charset='utf-8'><title>{html.escape(title)}</title>",
        "<meta name='viewport' content='width=device-width, initial-scale=1'>",
        f"<style>{_CSS}</style></head><body>",
        md.render(body),
    ]
    if foot.strip():
        out.append(f"<footer id='environment'>{md.renderInline(foot.strip())}</footer>")
    out.append("</body></html>")
    return "\n".join(out)
