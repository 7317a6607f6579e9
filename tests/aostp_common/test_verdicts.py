"""The Python enums of aostp_common.verdicts equal the aostp_msgs constants, value for value."""

from __future__ import annotations

import importlib

import pytest

from aostp_common import verdicts


@pytest.mark.parametrize("enum", list(verdicts.MESSAGE_CONSTANTS), ids=lambda e: e.__name__)
def test_enum_equals_message_constants(enum) -> None:
    msg_name, prefix = verdicts.MESSAGE_CONSTANTS[enum]
    msg = getattr(importlib.import_module("aostp_msgs.msg"), msg_name)
    for member in enum:
        assert getattr(msg, prefix + member.name) == member.value, (msg_name, member)
    # and the message has no constant of that family the enum lacks
    names = {n for n in dir(msg) if n.isupper() and n.startswith(prefix) and not n.startswith("_")}
    if prefix:
        assert names == {prefix + m.name for m in enum}
    elif enum is verdicts.Method:
        assert {m.name for m in enum} <= names


def test_method_name_of_unknown_value_is_the_number() -> None:
    assert verdicts.method_name(1) == "ORDER1"
    assert verdicts.method_name(99) == "99"
