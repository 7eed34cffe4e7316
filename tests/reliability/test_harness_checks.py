"""The fuzz property's own checks: a computed nan/inf in a message fails it, the user's text does not."""

from __future__ import annotations

from tests.reliability.harness import computed_non_finite


def test_a_computed_infinity_is_found():
    assert computed_non_finite("p10 is out of reach by inf mm", "MoveL p10, v100, fine, tool0;") == "inf"
    assert computed_non_finite("the norm is nan", "x := 1;") == "nan"


def test_code_quoted_in_backticks_is_the_users():
    assert computed_non_finite("unknown name `inf`", "x := inf;") is None
    assert computed_non_finite("unknown name `inf`", "x := 1;") is None


def test_a_word_the_input_holds_is_the_users_even_when_quotes_do_not_pair():
    # the quoted argument holds a backtick of its own, so stripping `...` leaves "INF" outside any quotes
    message = 'too many arguments for MoveL: `"a`b" + "INF"`'
    assert computed_non_finite(message, 'MoveL "a`b" + "INF";') is None
    assert computed_non_finite(message, 'MoveL "a`b" + "x";') == "INF"
