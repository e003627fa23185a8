"""The documentation runs: every ```python block of README.md and docs/*.md, and examples/*.py.

The blocks of one Markdown file run in order in one namespace (a later block may use the names
an earlier block of the same file defined, never those of another file), in a temporary
directory where ``examples/`` is the repository's, so the snippets' relative paths work and the
files they write are thrown away. Deprecation warnings are errors: a snippet must not use an
API that is on its way out (for example ``result["value"]`` instead of ``result.value``).

A one-line ``print(...)  # expected`` is checked: what it prints, with runs of whitespace made
one space, must equal the comment up to its first ``; ``, ``: ``, `` (`` or `` - `` (what
follows is an explanation). A print whose output is not a fixed value carries no comment on its
line.
"""

import os
import pathlib
import re
import subprocess
import sys
import warnings

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
FENCE = re.compile(r"^```python\n(.*?)^```", re.S | re.M)
CHECKED_PRINT = re.compile(r"^(\s*)print\((.*)\)\s+#\s*(.*)$")


def python_blocks(path):
    return FENCE.findall(path.read_text(encoding="utf-8"))


def expected_of(comment):
    text = " ".join(comment.split())
    cut = min((i for i in (text.find(s) for s in ("; ", ": ", " (", " - ")) if i >= 0), default=len(text))
    return text[:cut].strip()


def instrument(block):
    """The block with each commented one-line print replaced by a check of its output."""
    out = []
    for line in block.splitlines():
        m = CHECKED_PRINT.match(line)
        if m:
            indent, args, comment = m.groups()
            line = f"{indent}__check__({expected_of(comment)!r}, {args})"
        out.append(line)
    return "\n".join(out) + "\n"


def check(expected, *values):
    got = " ".join(" ".join(str(v).split()) for v in values)
    print(got)
    assert got == expected, f"printed {got!r}, the comment says {expected!r}"


@pytest.fixture
def in_scratch(tmp_path, monkeypatch):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_docs_have_python_blocks_and_the_examples_exist():
    counts = {p.name: len(python_blocks(p)) for p in DOCS}
    # the pages whose Python sections are the reference; a page losing its blocks is a mistake
    for name in ("README.md", "stiffness.md", "wrench.md", "fixtures.md", "objects.md"):
        assert counts[name] >= 1, f"{name} has no ```python block"
    assert sum(counts.values()) >= 8
    assert {p.name for p in EXAMPLES} >= {"trimesh_grasp.py", "score_batch.py", "fixture.py", "stiffness.py"}


def test_a_commented_print_is_checked():
    ns = {"__check__": check}
    exec(instrument("print(1 + 1, 'a')   # 2 a: an explanation"), ns)
    with pytest.raises(AssertionError, match="printed '3'"):
        exec(instrument("print(1 + 2)   # 4"), ns)
    assert expected_of("[0.5   0.125] [0, 0, 1, 3]") == "[0.5 0.125] [0, 0, 1, 3]"
    assert expected_of("-2.8854 True True; also r.bound") == "-2.8854 True True"


@pytest.mark.parametrize("path", [p for p in DOCS if python_blocks(p)], ids=lambda p: p.name)
def test_every_python_block_of_a_page_runs_and_prints_what_it_says(path, in_scratch):
    ns = {"__name__": f"doc_{path.stem}", "__check__": check}
    checked = 0
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        for i, block in enumerate(python_blocks(path)):
            code = instrument(block)
            checked += code.count("__check__(")
            exec(compile(code, f"{path.name}, python block {i + 1}", "exec"), ns)
    assert checked >= 1, f"{path.name}: no print states its output"


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_every_example_runs(example, tmp_path):
    # each example asserts its own values (the papers' where there are any) and prints them
    r = subprocess.run([sys.executable, str(example)], cwd=tmp_path, capture_output=True, text=True,
                       timeout=600, env={**os.environ, "PYTHONWARNINGS": "error::DeprecationWarning"})
    assert r.returncode == 0, f"{example.name} failed:\n{r.stdout}\n{r.stderr}"
    assert r.stdout.strip(), f"{example.name} printed nothing"
