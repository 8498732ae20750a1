"""The brlv-first-step command: Talos's first step connected, timed and executed."""

import json

from planner.demos import first_step_main


def test_first_step_executes_in_pybullet(tmp_path):
    """Every transition has a timing window, executes without fall or lost grasp, slips
    less than 2 cm and keeps the motors within their limit; GIF, plot and report written."""
    assert first_step_main(["--out", str(tmp_path), "--frame-every", "2000"]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    assert [r["transition"] for r in report] == [
        "initial->remove",
        "remove->reach",
        "reach->suspend",
    ]
    for r in report:
        lo, hi = r["window"]
        assert lo <= r["duration"] <= hi
        ex = r["execution"]
        assert ex["success"] and not ex["fall"]
        assert max(ex["max_slip"].values()) < 0.02
        assert ex["peak_tau_ratio"] <= 1.0 + 1e-9
    assert (tmp_path / "first_step.gif").read_bytes()[:6] == b"GIF89a"
    assert (tmp_path / "timing.png").stat().st_size > 10_000
