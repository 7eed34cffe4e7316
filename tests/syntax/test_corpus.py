"""Every real RAPID file of ../shared/corpus parses; structural errors only where the file really is not RAPID."""

from __future__ import annotations

from pathlib import Path

from rapidlint import lint_paths
from rapidlint.source import SourceFile, is_rapid_path
from rapidlint.syntax import parse

# Files that are really not valid RAPID, checked by reading them.
NOT_RAPID = {
    # A driver *template*: `CONST num MONITOR_PORT := {{PORT}};` is filled in by Machina before upload.
    "RobotExMachina__Machina.NET/src/Machina/Resources/DriverModules/ABB/Machina_ABB_Monitor.mod": 1,
    # Same template mechanism: `{{HOSTNAME}}` and `{{PORT}}` on lines 61-62.
    "RobotExMachina__Machina.NET/src/Machina/Resources/DriverModules/ABB/machina_abb_driver.mod": 2,
    # Damaged in the repository: module RNL_E_MainManager was pasted into line 10 of a copy of RNL_B_try.mod, in
    # the middle of `IF errno=ERR_REFUNKDAT`; the rest of RNL_B_try follows its ENDMODULE (line 59), ending in
    # `ENDMODULEs`. Two defects, two findings: the paste and the tail.
    "byte-motion__RNL_RAPIDLibrary/INSTALLED_RAPID/RNL_E_MainManager.mod": 2,
}


def rapid_files(root):
    return sorted(p for p in root.rglob("*") if p.is_file() and is_rapid_path(p))


def test_every_corpus_file_parses(corpus_dir) -> None:
    files = rapid_files(corpus_dir)
    assert len(files) > 200
    broken = {}
    for path in files:
        result = parse(SourceFile.read(path))
        rel = str(path.relative_to(corpus_dir))
        if result.problems and len(result.problems) != NOT_RAPID.get(rel):
            broken[rel] = [(p.span.line, p.message) for p in result.problems]
    assert broken == {}


def test_zero_structural_errors_on_the_corpus(corpus_dir) -> None:
    errors: dict[str, int] = {}
    for repo in sorted(p for p in corpus_dir.iterdir() if p.is_dir()):
        report = lint_paths([repo])
        for d in report.diagnostics:
            if d.tier.value == "structural" and d.severity.value == "error":
                rel = str(Path(d.location.path).resolve().relative_to(corpus_dir.resolve()))
                errors[rel] = errors.get(rel, 0) + 1
    assert errors == NOT_RAPID
