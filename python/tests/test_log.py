# SPDX-License-Identifier: BSD-3-Clause
"""set_log_level(): the library's log (sast's, DART's, OMPL's messages) on stderr."""
import pytest

import sast
from conftest import assert_valid


def test_the_level_decides_what_reaches_stderr(swap2, capfd):
    assert sast.log_level() == "info"
    try:
        sast.set_log_level("trace")  # as `sast -vv`: everything OMPL says
        assert sast.log_level() == "trace"
        result = sast.Sast(swap2, seed=1, time_limit=120).solve()
        assert result.status == sast.SastStatus.Solved, result.reason
        out, err = capfd.readouterr()
        assert "ompl: " in err and out == ""
        sast.set_log_level("warning")  # as `sast -q`
        assert_valid(swap2, result.plan)
        assert_valid(swap2, sast.Sast(swap2, seed=1, time_limit=120).solve().plan)
        assert capfd.readouterr() == ("", "")
    finally:
        sast.set_log_level("info")
    assert sast.log_level() == "info"


def test_an_unknown_level_raises_value_error_naming_the_levels():
    with pytest.raises(ValueError, match=(
            r"^set_log_level: unknown level 'verbose' \(expected one of trace, debug, info, "
            r"warning, error, critical, off\)$")):
        sast.set_log_level("verbose")
    assert sast.log_level() == "info"
