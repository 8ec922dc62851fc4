"""Every report caption names the rule that makes its product, the rules it comes from,
and the package functions that compute it, and every name is one the workflow and the
package have: the reader goes from a figure in the report to its code in two hops."""

import importlib
import re
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
RULES = REPOSITORY / "workflow" / "rules"
CAPTIONS = sorted(path for path in (REPOSITORY / "workflow" / "report").glob("*.rst") if path.stem != "workflow")
MADE_BY = re.compile(r"Made by rule ``(\w+)`` \(``workflow/rules/(\w+\.smk)``\) from (.+?); computed by (.+?)\.\s*$",
                     re.S)


def _rules_and_captions():
    """{rule: (rules file, [caption stems])} of the rules written out in workflow/rules."""
    found = {}
    for path in RULES.glob("*.smk"):
        text = path.read_text()
        for match in re.finditer(r"^rule (\w+):(.*?)(?=^rule |\Z)", text, re.S | re.M):
            found[match.group(1)] = (path.name, re.findall(r'caption="\.\./report/(\w+)\.rst"', match.group(2)))
    return found


RULE_CAPTIONS = _rules_and_captions()


@pytest.mark.parametrize("caption", CAPTIONS, ids=lambda path: path.stem)
def test_the_caption_names_its_rule_its_sources_and_its_functions(caption):
    match = MADE_BY.search(caption.read_text())
    assert match, f"{caption.name} does not end with 'Made by rule ... computed by ...'"
    rule, rules_file, upstream, functions = match.groups()
    assert rule in RULE_CAPTIONS, f"{caption.name}: no rule {rule}"
    assert RULE_CAPTIONS[rule][0] == rules_file, f"{caption.name}: {rule} is not in {rules_file}"
    assert caption.stem in RULE_CAPTIONS[rule][1], f"{caption.name}: rule {rule} does not use this caption"
    for name in re.findall(r"``(\w+)``", upstream):  # the loop-made video jobs are named with <placeholders>
        assert name in RULE_CAPTIONS, f"{caption.name}: no rule {name}"
    for name in re.findall(r"``([\w.]+)``", functions):
        module, attribute = name.rsplit(".", 1)
        assert hasattr(importlib.import_module(module), attribute), f"{caption.name}: {name} does not exist"


def test_every_caption_of_a_rule_exists():
    used = {stem for _, stems in RULE_CAPTIONS.values() for stem in stems}
    assert used == {path.stem for path in CAPTIONS}
