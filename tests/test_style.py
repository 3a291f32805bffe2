"""The code's shape, enforced: layers (import-linter), lint (ruff), no private names imported across modules,
nothing cited from outside the repository, no broken relative link in the documents."""

import ast
import re
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "rlfd_teach"


def tool(name: str) -> str:
    """The console script ``name`` of this interpreter's environment (or on PATH)."""
    local = Path(sys.executable).with_name(name)
    found = str(local) if local.exists() else shutil.which(name)
    if found is None:
        pytest.fail(f"{name} is not installed: pip install -e '.[test]' (it is a test dependency)")
    return found


def run(*command: str) -> subprocess.CompletedProcess:
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_imports_go_down_the_layers():
    """import-linter's layers contract in pyproject.toml ([tool.importlinter]; CONTRIBUTING.md lists the layers)."""
    result = run(tool("lint-imports"), "--no-cache")
    assert result.returncode == 0, result.stdout + result.stderr


def test_ruff_is_clean():
    """pyflakes, pycodestyle, isort and numpydoc-style docstrings of the public API ([tool.ruff] in pyproject.toml)."""
    result = run(tool("ruff"), "check", "--no-cache", ".")
    assert result.returncode == 0, result.stdout + result.stderr


def private_cross_imports(package: Path = PACKAGE) -> list[str]:
    """``from X import _name`` where X is another module of the package: a private helper used as if public."""
    found = []
    for path in sorted(package.rglob("*.py")):
        module = ".".join(path.relative_to(package.parent).with_suffix("").parts)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                private = [alias.name for alias in node.names if alias.name.startswith("_")
                           and not alias.name.startswith("__") and not (path.parent / f"{alias.name}.py").exists()]
                if private and not (node.level == 0 and not (node.module or "").startswith("rlfd_teach")):
                    found.append(f"{module}:{node.lineno} imports {', '.join(private)} from "
                                 f"{'.' * node.level}{node.module or ''}")
    return found


def test_no_private_helper_is_imported_across_modules():
    assert private_cross_imports() == []


def test_the_private_import_finder_finds_one(tmp_path):
    """The finder above can fail: a package whose module imports another's private helper is reported."""
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "a.py").write_text("def _helper():\n    return 1\n")
    (package / "b.py").write_text("from .a import _helper\n")
    assert private_cross_imports(package) == ["pkg.b:1 imports _helper from .a"]


#: What no file may cite: a design note or the paper's text kept outside the repository (a reader has neither;
#: CONTRIBUTING.md, "Nothing cites a file the repository does not hold").  Built from pieces so that this file,
#: which is tracked too, does not cite them itself.
OUTSIDE_CITATIONS = re.compile("|".join([r"\bDES" + r"IGN\b", r"\.\./" + "shared", "shared/" + "seed",
                                         "000_" + "2d065eed"]).encode())


def tracked_files(root: Path = ROOT) -> list[Path]:
    """The files git tracks under ``root`` (a fresh clone's files, nothing ignored or untracked)."""
    if shutil.which("git") is None:
        pytest.fail("git is not installed: these checks read the tracked files of a clone")
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True, timeout=60)
    assert listed.returncode == 0, listed.stderr.decode(errors="replace")
    return [root / name for name in listed.stdout.decode().split("\0") if name and (root / name).is_file()]


def outside_citations(paths: list[Path], root: Path = ROOT) -> list[str]:
    """``path:line: text`` for every line of a text file that cites a file outside the repository."""
    found = []
    for path in paths:
        content = path.read_bytes()
        if b"\0" in content:  # binary data (arrays, images) cites nothing
            continue
        for number, line in enumerate(content.splitlines(), 1):
            if OUTSIDE_CITATIONS.search(line):
                found.append(f"{path.relative_to(root).as_posix()}:{number}: {line.decode(errors='replace').strip()}")
    return found


def test_nothing_cites_a_file_outside_the_repository():
    """The project explains itself: its design is docs/architecture.md, the paper is cited by section and equation."""
    found = outside_citations(tracked_files())
    assert found == [], "cite docs/architecture.md (with its section) instead:\n" + "\n".join(found)


def test_the_citation_finder_finds_one(tmp_path):
    """The finder above can fail: a design note, the shared folder and the seed text are found, a plain 'design' not."""
    (tmp_path / "a.py").write_text('"""See DES' + 'IGN.md, principle 6."""\nx = 1  # the design of x\n')
    (tmp_path / "b.md").write_text("The paper: [text](../shar" + "ed/seed/000_" + "2d065eed7d462935.txt).\n")
    (tmp_path / "c.npz").write_bytes(b"\0DES" + b"IGN")
    found = outside_citations(sorted(tmp_path.iterdir()), tmp_path)
    assert [hit.split(": ")[0] for hit in found] == ["a.py:1", "b.md:1"]


#: The documents a reader follows links in.
DOCUMENTS = ("README.md", "CONTRIBUTING.md", "docs/**/*.md")
FENCED_CODE = re.compile(r"^ {0,3}(```|~~~).*?^ {0,3}\1", re.MULTILINE | re.DOTALL)
INLINE_CODE = re.compile(r"(`+).+?\1", re.DOTALL)
INLINE_LINK = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+[\"'(][^)]*)?\)")
REFERENCE_LINK = re.compile(r"^ {0,3}\[[^\]]+\]:\s*<?([^\s>]+)", re.MULTILINE)
HTML_LINK = re.compile(r"""\b(?:href|src)\s*=\s*["']([^"']+)["']""")


def relative_link_targets(text: str) -> list[str]:
    """The relative targets of the markdown (and HTML) links in ``text``, outside code; anchors and queries cut."""
    prose = INLINE_CODE.sub("", FENCED_CODE.sub("", text))
    targets = [match.group(1) for pattern in (INLINE_LINK, REFERENCE_LINK, HTML_LINK)
               for match in pattern.finditer(prose)]
    relative = [target for target in targets if not re.match(r"[a-zA-Z][a-zA-Z0-9+.-]*:|#|/", target)]
    return [unquote(re.split("[#?]", target)[0]) for target in relative]


def broken_links(documents: list[Path], root: Path = ROOT) -> list[str]:
    """``document: target`` for every relative link whose file (or folder) does not exist."""
    broken = []
    for document in documents:
        for target in relative_link_targets(document.read_text(encoding="utf-8")):
            if not (document.parent / target).exists():
                broken.append(f"{document.relative_to(root).as_posix()}: {target}")
    return broken


def test_every_relative_link_in_the_documents_points_at_a_file():
    documents = sorted({path for pattern in DOCUMENTS for path in ROOT.glob(pattern)})
    assert {"README.md", "CONTRIBUTING.md"} <= {path.name for path in documents}
    assert broken_links(documents) == []


def test_the_link_checker_finds_a_broken_link(tmp_path):
    """Links to missing files are found; web links, anchors and links shown as code are not links to check."""
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "there.md").write_text("# There\n")
    (tmp_path / "README.md").write_text(
        "[ok](docs/there.md#there) [gone](docs/gone.md) ![img](docs/figure.png \"title\") [web](https://example.org/x)\n"
        "[top](#top) `[code](docs/code.md)`\n\n```\n[fenced](docs/fenced.md)\n```\n\n[ref]: docs/ref%20file.md\n"
        '<img src="docs/picture.png">\n'
    )
    assert broken_links([tmp_path / "README.md"], tmp_path) == [
        "README.md: docs/gone.md", "README.md: docs/figure.png", "README.md: docs/ref file.md",
        "README.md: docs/picture.png",
    ]
