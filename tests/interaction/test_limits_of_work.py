"""The interaction model refuses work beyond solver.limits before allocating it
(docs/reliability.md): a WorkLimitError naming the input, not a MemoryError or a hang."""

from __future__ import annotations

import pytest

from solver.interaction.passage import InteractionSettings, reduce_structure, simulate
from solver.interaction.track import SlabTrack, build_structure
from solver.interaction.vehicle import hslm_a_vehicle
from solver.limits import MAX_TIME_STEPS, MAX_TRACK_ELEMENTS, WorkLimitError
from solver.model.bridge import Bridge

BRIDGE = Bridge.uniform([20.0], 2.4317e10, 15000.0, 0.01)


def test_a_track_of_too_many_elements_is_refused() -> None:
    with pytest.raises(WorkLimitError, match=f"limit {MAX_TRACK_ELEMENTS}"):
        build_structure(BRIDGE, SlabTrack(), track_length=1e300)


def test_a_passage_of_too_many_steps_is_refused() -> None:
    reduced = reduce_structure(build_structure(BRIDGE, SlabTrack(), track_length=100.0), 100.0)
    st = InteractionSettings(step_length=1e-6)
    with pytest.raises(WorkLimitError, match=f"limit {MAX_TIME_STEPS}"):
        simulate(reduced, hslm_a_vehicle(1), 80.0, None, st)


def test_a_profile_of_too_many_points_is_refused_before_it_is_made() -> None:
    """A synthesised or smooth profile over 1e300 m (a unit slip) stops at once, naming the
    length and step, instead of allocating (MAX_PROFILE_POINTS, docs/reliability.md)."""
    from solver.interaction.irregularity import GERMAN_LOW, smooth_profile, synthesise
    from solver.limits import MAX_PROFILE_POINTS

    with pytest.raises(
        WorkLimitError, match=rf"length = 1e\+300 m.*\(limit {MAX_PROFILE_POINTS}\)"
    ):
        synthesise(GERMAN_LOW, 1e300, 0.05, 7)
    with pytest.raises(WorkLimitError, match=f"limit {MAX_PROFILE_POINTS}"):
        smooth_profile(400.0, 1e-9)


def test_a_profile_file_of_too_many_points_stops_reading_at_the_limit(
    tmp_path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """read_profile_csv stops at the first row beyond the limit (here lowered to 100) and names
    the file and line; a file at the limit is read whole."""
    import solver.interaction.irregularity.profile as profile_mod
    import solver.interaction.irregularity.profile_csv as csv_mod
    from solver.interaction.irregularity import read_profile_csv

    monkeypatch.setattr(csv_mod, "MAX_PROFILE_POINTS", 100)
    monkeypatch.setattr(profile_mod, "MAX_PROFILE_POINTS", 100)
    path = tmp_path / "long.csv"
    path.write_text("x_m,r_mm\n" + "".join(f"{i * 0.05:.2f},0.1\n" for i in range(1000)))
    with pytest.raises(WorkLimitError, match=r"long\.csv, line 102: 101 profile points"):
        read_profile_csv(path)
    ok = tmp_path / "ok.csv"
    ok.write_text("x_m,r_mm\n" + "".join(f"{i * 0.05:.2f},0.1\n" for i in range(100)))
    assert read_profile_csv(ok).x.size == 100
