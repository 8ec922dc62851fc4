"""Config errors in a few lines: the key, its value and what the schema allows there."""

import pytest
import yaml
from jsonschema import Draft202012Validator

from conftest import REPO
from leishsim.config_errors import allowed_values, config_error_message, config_file_problem, key_path

SCHEMA = yaml.safe_load((REPO / "workflow" / "schemas" / "config.schema.yaml").read_text())


def only_error(section, changes):
    """The one schema error of the paper config with ``changes`` made in ``section`` (None: top level)."""
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    (config if section is None else config[section]).update(changes)
    errors = list(Draft202012Validator(SCHEMA).iter_errors(config))
    assert len(errors) == 1, errors
    return errors[0]


def test_key_paths_are_dotted_with_list_positions():
    assert key_path(["long_time", "runs", "a", "h"]) == "long_time.runs.a.h"
    assert key_path(["videos", 0, "fps"]) == "videos[0].fps"
    assert key_path([]) == "(top level)"


def test_allowed_values_name_type_enum_and_bounds():
    assert allowed_values({"type": "integer", "minimum": 0, "maximum": 5}) == "integer, ≥ 0, ≤ 5"
    assert allowed_values({"type": "string", "enum": ["puller", "pusher"]}) == 'one of "puller", "pusher"'


@pytest.mark.parametrize("section, key", [(None, "swimer"), ("beat", "amplitdue")])
def test_an_unknown_key_is_named_with_the_keys_allowed_there(section, key):
    message = config_error_message(only_error(section, {key: 1}))
    assert f"unknown config key '{key}'" in message
    allowed = SCHEMA["properties"] if section is None else SCHEMA["properties"][section]["properties"]
    assert ", ".join(sorted(allowed)) in message
    assert len(message.splitlines()) <= 4


def test_a_bad_value_is_named_with_its_bound_and_description():
    message = config_error_message(only_error("beat", {"amplitude": 0}))
    assert message.splitlines()[0] == "config key beat.amplitude = 0: 0 is less than or equal to the minimum of 0"
    assert "allowed: number, > 0" in message and "Amplitude A of the wave" in message


@pytest.mark.parametrize("text, expected", [
    ("- a\n- b\n", "holds a list, not a mapping of config keys"),
    ("just text\n", 'holds a single value ("just text"), not a mapping of config keys'),
    ("", "holds nothing, not a mapping"),
    ("swimmer: {body_length: [1,\n  beat: 3\n", "line 3, column 1: not valid YAML (expected ',' or ']'"),
    ("swimmer: caf\xe9\n", "not valid YAML"),
])
def test_a_config_file_that_is_no_mapping_is_named_with_its_line(tmp_path, text, expected):
    """What Snakemake refuses before the workflow is read, in words that name no file."""
    path = tmp_path / "mine.yaml"
    path.write_bytes(text.encode("latin-1"))  # the last case: text that is not UTF-8
    problem = config_file_problem(path)
    assert problem.startswith(f"{path}") and expected in problem, problem


def test_the_shipped_config_files_are_mappings():
    assert config_file_problem(REPO / "config" / "config.yaml") is None
    assert config_file_problem(REPO / "config" / "quick.yaml") is None
