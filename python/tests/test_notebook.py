# SPDX-License-Identifier: GPL-3.0-or-later
"""What a notebook shows: Run and Scene as HTML tables (every text escaped), run.plot() with the
paper's Fig. 6 and 7 panels (matplotlib), the sweep table and the trace as pandas DataFrames with
the right dtypes — and a clear ImportError naming the package when matplotlib or pandas is not
there."""
import html.parser
import sys

import numpy as np
import pytest

import posturelab


class Cells(html.parser.HTMLParser):
    """The text of every <caption>, <th> and <td> of an HTML table, as a browser reads it."""

    def __init__(self, markup):
        super().__init__()
        self.cells, self.tags, self.inside = [], [], None
        self.feed(markup)

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        if tag in ("caption", "th", "td"):
            self.inside = tag
            self.cells.append("")

    def handle_endtag(self, tag):
        self.inside = None

    def handle_data(self, data):
        if self.inside:
            self.cells[-1] += data


@pytest.fixture(scope="module")
def scene(scenes_dir):
    return posturelab.load_scene(scenes_dir / "paper.json")


@pytest.fixture(scope="module")
def run(scene):
    return posturelab.simulate(scene, "pd")  # a collision: a message in the caption


def test_a_runs_html_is_its_summary_table(run):
    cells = Cells(run._repr_html_())
    assert set(cells.tags) == {"table", "caption", "tr", "th", "td"}
    assert cells.cells[0] == f"posturelab.Run pd on rigid: collision, 1600 steps ({run.message})"
    pairs = dict(zip(cells.cells[3::2], cells.cells[4::2]))
    assert list(pairs) == list(run.summary)
    assert float(pairs["max_posture_error"]) == pytest.approx(run.summary["max_posture_error"], rel=1e-5)
    assert pairs["status"] == "collision"


def test_a_scenes_html_lists_its_parameters_escaped(scene):
    d = scene.to_dict()
    d["name"] = "<script>alert('x')</script> & co"
    d["controller"]["kp"] = 6.5
    evil = posturelab.scene_from_dict(d)
    markup = evil._repr_html_()
    assert "<script>" not in markup
    cells = Cells(markup)
    assert set(cells.tags) == {"table", "caption", "tr", "th", "td"}  # no tag from the name
    assert cells.cells[0] == "posturelab.Scene '<script>alert('x')</script> & co': 10 links"
    pairs = dict(zip(cells.cells[3::2], cells.cells[4::2]))
    assert pairs["/controller/kp"] == "6.5"
    assert pairs["/arm/links"] == "10"
    assert pairs["/arm/link_length"] == "0.08"
    assert pairs["/obstacles"] == "3 obstacles"


def test_a_sweep_tables_html_has_a_row_per_run(scene):
    table = posturelab.sweep(scene, {"/controller/kp": [2.0, 4.0]}, controller="all")
    cells = Cells(table._repr_html_())
    assert cells.cells[:len(table)] == list(table)
    assert len(cells.cells) == len(table) * (1 + table.runs)


def test_plot_draws_the_papers_fig_6_and_7_panels(run, tmp_path):
    import matplotlib  # python3-matplotlib: packaging/install-deps.sh
    matplotlib.use("Agg")
    figure = run.plot()
    nominal, inputs, errors = figure.axes
    t = run.trace[:, run.columns.index("t")]
    assert len(nominal.lines) == len(inputs.lines) == 10  # one curve per joint
    for i, (a, b) in enumerate(zip(nominal.lines, inputs.lines), start=1):
        assert np.array_equal(a.get_xdata(), t)
        assert np.array_equal(a.get_ydata(), run.trace[:, run.columns.index(f"tau_ff_{i}")])
        assert np.array_equal(b.get_ydata(), run.trace[:, run.columns.index(f"tau_{i}")])
    assert [line.get_label() for line in errors.lines] == ["posture error [rad]", "tip error [m]"]
    assert np.array_equal(errors.lines[0].get_ydata(), run.trace[:, run.columns.index("posture_error")])
    assert "Fig. 6" in nominal.get_title() and "Fig. 7" in errors.get_title()
    assert errors.get_xlabel() == "t [s]" and nominal.get_ylabel() == "τ_ff [N·m]"
    figure.savefig(tmp_path / "run.png")
    assert (tmp_path / "run.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run.plot(figure) is figure and len(figure.axes) == 3  # drawn again into the same figure


def test_the_sweep_table_as_pandas(scene):
    import pandas  # python3-pandas: packaging/install-deps.sh
    table = posturelab.sweep(scene, {"/controller/kp": [2.0, 4.0], "/simulation/integrator": "euler,rk4"},
                             controller=["pd", "feedforward"])
    frame = table.to_pandas()
    assert frame.index.name == "run" and frame.index.dtype == np.int64
    assert frame.index.tolist() == table["run"].tolist()
    assert list(frame.columns) == [name for name in table if name != "run"]
    for name in ["/controller/kp", "max_posture_error", "spectral_radius", "sim_seconds"]:
        assert frame[name].dtype == np.float64, name
        assert np.array_equal(frame[name].to_numpy(), table[name], equal_nan=True), name
    assert frame["steps"].dtype == np.int64
    for name in ["controller", "plant", "status", "/simulation/integrator"]:
        assert isinstance(frame[name].dtype, pandas.CategoricalDtype), name
        assert frame[name].astype(str).tolist() == table[name].tolist(), name
    assert frame.groupby("controller", observed=True)["max_posture_error"].min()["feedforward"] == \
           table["max_posture_error"][table["controller"] == "feedforward"].min()


def test_the_trace_as_pandas(run):
    import pandas  # noqa: F401 (trace_frame needs it)
    frame = run.trace_frame()
    assert list(frame.columns) == run.columns
    assert len(frame) == run.trace.shape[0]
    assert frame["collision"].dtype == np.bool_ and frame["collision"].any()  # the pd run collides
    assert frame["contact_links"].dtype == np.int64
    floats = [name for name in run.columns if name not in ("collision", "contact_links")]
    assert all(frame[name].dtype == np.float64 for name in floats)
    assert np.array_equal(frame[floats].to_numpy(), run.trace[:, [run.columns.index(n) for n in floats]])
    frame.loc[0, "t"] = 99.0  # a copy: the run's trace stays as it was
    assert run.trace[0, 0] == 0.0


@pytest.mark.parametrize("hidden, call, package", [
    ("matplotlib", lambda run, table: run.plot(), "python3-matplotlib"),
    ("pandas", lambda run, table: run.trace_frame(), "python3-pandas"),
    ("pandas", lambda run, table: table.to_pandas(), "python3-pandas"),
])
def test_without_the_library_the_error_says_what_to_install(monkeypatch, scene, run, hidden, call, package):
    table = posturelab.sweep(scene, {"/controller/kp": [2.0]})
    for name in list(sys.modules):
        if name == hidden or name.startswith(hidden + "."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, hidden, None)  # import raises ImportError
    with pytest.raises(ImportError, match=f"apt-get install {package}"):
        call(run, table)
