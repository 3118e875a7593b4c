"""YAML is read strictly: no key twice, no alias bombs, no NaN, UTF-8 text only; errors name file and key."""

from __future__ import annotations

import pytest

from hzd_cli.errors import ConfigError
from hzd_cli.io.config import load_yaml
from hzd_cli.io.strict_yaml import MAX_SHOWN, parse_yaml, shown

BOMB = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, "
    f"*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}]\n"
    for i in range(8))


def test_a_key_given_twice_names_the_key_and_both_lines():
    with pytest.raises(ConfigError) as caught:
        parse_yaml("fit-human:\n  starts: 2\n  seed: 1\n  starts: 3\n", "c.yaml")
    assert "c.yaml" in str(caught.value) and "'starts'" in str(caught.value)
    assert "line 2" in str(caught.value) and "line 4" in str(caught.value)


def test_the_same_key_in_two_mappings_and_merge_keys_are_fine():
    assert parse_yaml("a: {x: 1}\nb: {x: 2}\n") == {"a": {"x": 1}, "b": {"x": 2}}
    assert parse_yaml("base: &b {x: 1, y: 2}\nc:\n  <<: *b\n  x: 3\n")["c"] == {"x": 3, "y": 2}


def test_an_alias_bomb_is_refused_in_a_short_message():
    assert len(BOMB) < 1000
    with pytest.raises(ConfigError) as caught:
        parse_yaml(BOMB, "bomb.yaml")
    assert "aliases expand" in str(caught.value) and len(str(caught.value)) < 300


def test_a_few_aliases_are_fine():
    assert parse_yaml("a: &a [1, 2]\nb: *a\n") == {"a": [1, 2], "b": [1, 2]}


@pytest.mark.parametrize("text,key", [("epsilon: .nan\n", "epsilon"), ("a: {b: [1, -.inf]}\n", "a.b.1")])
def test_non_finite_numbers_are_refused_naming_the_key(text, key):
    with pytest.raises(ConfigError) as caught:
        parse_yaml(text, "g.yaml")
    assert f"key '{key}'" in str(caught.value) and "finite" in str(caught.value)


@pytest.mark.parametrize("data,what", [(b"a: 1\n\x00\x01", "binary"), (b"a: \xff\xfe\n", "not UTF-8")])
def test_binary_and_non_utf8_files_are_refused(tmp_path, data, what):
    path = tmp_path / "c.yaml"
    path.write_bytes(data)
    with pytest.raises(ConfigError, match=what):
        load_yaml(path)


def test_a_folder_is_not_a_yaml_file(tmp_path):
    with pytest.raises(ConfigError, match="is a folder"):
        load_yaml(tmp_path)


def test_shown_cuts_long_values():
    assert len(shown("x" * 10_000)) < MAX_SHOWN + 40 and shown(1.5) == "1.5"
