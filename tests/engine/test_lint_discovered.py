"""The engine entry points of long-lived clients (the language server): discover once, lint one task's plan with
an editor buffer in place of the file, reuse unchanged syntax trees, run some tiers only, re-read configuration."""

from __future__ import annotations

from pathlib import Path

from rapidlint.diagnostics import Tier
from rapidlint.engine import Linter
from rapidlint.source import SourceFile
from rapidlint.task import Discovered

MAIN = """MODULE MainMod
  PROC main()
    helper;
  ENDPROC
ENDMODULE
"""
LIB = """MODULE LibMod
  PROC helper()
    TPWrite "hi";
  ENDPROC
ENDMODULE
"""


def _tree(tmp_path: Path) -> Path:
    a = tmp_path / "progA"
    a.mkdir()
    (a / "Main.mod").write_text(MAIN)
    (a / "Lib.mod").write_text(LIB)
    b = tmp_path / "progB"
    b.mkdir()
    (b / "Other.mod").write_text(MAIN.replace("helper;", "TPWrite \"b\";"))
    return tmp_path


def _plan_of(found: Discovered, path: Path) -> Discovered:
    plans = [p for p in found.plans if path.resolve() in {q.resolve() for q in p.paths}]
    return Discovered(plans=plans)


def test_lint_one_plan_with_a_buffer_override(tmp_path):
    root = _tree(tmp_path)
    linter = Linter(no_plugins=True)
    found = linter.discover([root])
    main = root / "progA" / "Main.mod"
    one = _plan_of(found, main)
    everything = linter.lint_discovered(one)  # one directory plan, split into two programs after parsing
    assert sorted(Path(f).name for f in everything.files) == ["Lib.mod", "Main.mod", "Other.mod"]
    assert len(everything.tasks) == 2
    report = linter.lint_discovered(one, only=[main])
    assert sorted(Path(f).name for f in report.files) == ["Lib.mod", "Main.mod"]
    assert len(report.tasks) == 1
    assert not [d for d in report.diagnostics if d.code.startswith("RL2")]
    # the buffer calls a routine nothing declares: the task sees the buffer, not the file on disk
    edited = SourceFile.from_text(MAIN.replace("helper;", "nothere;"), str(main))
    report = linter.lint_discovered(one, sources={main.resolve(): edited}, only=[main])
    assert any("nothere" in d.message for d in report.diagnostics), report.diagnostics


def test_reuse_parses_keeps_the_tree_of_an_unchanged_file(tmp_path):
    root = _tree(tmp_path)
    linter = Linter(no_plugins=True, reuse_parses=True)
    one = _plan_of(linter.discover([root]), root / "progA" / "Main.mod")
    first = linter.lint_discovered(one)
    lib = next(p for p in first.parsed if p.endswith("Lib.mod"))
    main = root / "progA" / "Main.mod"
    edited = SourceFile.from_text(MAIN + "\n", str(main))
    second = linter.lint_discovered(one, sources={main.resolve(): edited})
    assert second.parsed[lib].program is first.parsed[lib].program
    main_key = next(p for p in first.parsed if p.endswith("Main.mod"))
    assert second.parsed[main_key].program is not first.parsed[main_key].program
    assert len(linter.parses) == 3  # one tree per path (Other.mod too), however many edits


def test_tiers_restricts_the_rules_that_run(tmp_path):
    f = tmp_path / "t.mod"
    f.write_text("MODULE T\n  PROC main()\n    nothere;\n  ENDPROC\nENDMODULE\n")
    structural = Linter(no_plugins=True, tiers={Tier.structural}).lint_paths([f])
    assert not [d for d in structural.diagnostics if d.tier is Tier.semantic]
    full = Linter(no_plugins=True).lint_paths([f])
    assert [d for d in full.diagnostics if d.tier is Tier.semantic]


def test_reload_config_reads_a_changed_configuration(tmp_path):
    f = tmp_path / "t.mod"
    f.write_text("MODULE T\n  PROC main()\n    nothere;\n  ENDPROC\nENDMODULE\n")
    linter = Linter(no_plugins=True)
    codes = {d.code for d in linter.lint_paths([f]).diagnostics}
    assert codes
    code = sorted(c for c in codes if c.startswith("RL2"))[0]
    (tmp_path / "rapidlint.toml").write_text(f'ignore = ["{code}"]\n')
    assert code in {d.code for d in linter.lint_paths([f]).diagnostics}  # cached until told
    linter.reload_config()
    assert code not in {d.code for d in linter.lint_paths([f]).diagnostics}
