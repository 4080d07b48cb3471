# SPDX-License-Identifier: GPL-3.0-or-later
"""PostureLab: curve-constrained hyper-redundant planar arms from Python.

The engine of the ``posturelab`` workbench and ``posturelab-cli``: serpenoid kinematics
(a1, a2, alpha0), the arm's dynamics and posture-space path tracking, with the command line's
numbers. The compiled part is ``posturelab._posturelab``; this package adds what Python
tools use: pickling-friendly sweep tables, sweeps on any ``concurrent.futures`` executor
(a ``ProcessPoolExecutor``, a Dask ``distributed.Client``), pandas frames, matplotlib plots
and Jupyter's HTML views.

Examples
--------
>>> import posturelab
>>> scene = posturelab.load_scene("scenes/paper.json")
>>> run = posturelab.simulate(scene, "feedforward")
>>> run.status
'ok'
"""
from __future__ import annotations

import html
import math
import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _posturelab
from ._posturelab import Run, Scene, __version__

__all__ = [
    "Run",
    "Scene",
    "SweepTable",
    "__version__",
    "fk",
    "ik",
    "load_scene",
    "plan",
    "retime",
    "scene_from_dict",
    "simulate",
    "stability",
    "sweep",
]

def load_scene(path: Union[str, "os.PathLike[str]"]) -> Scene:
    """Reads and validates a scene file, as ``posturelab-cli validate`` does.

    Parameters
    ----------
    path : str or os.PathLike
        A scene file (JSON, format "posturelab-scene", version 1).

    Returns
    -------
    Scene
        The validated scene (defaults filled in, unknown keys kept for saving).

    Raises
    ------
    ValueError
        The file cannot be read or is not a valid scene; the message names the key as a JSON
        pointer and the reason (``/controller/kp: must be ≥ 0 (got -1)``).

    Examples
    --------
    >>> scene = posturelab.load_scene("scenes/paper.json")
    >>> scene.links
    10
    """
    return _posturelab.load_scene(path)


def scene_from_dict(d: Mapping[str, Any]) -> Scene:
    """A scene from the dict of a scene file (as ``json.load`` gives it).

    Parameters
    ----------
    d : mapping
        The scene file's content; NumPy arrays and scalars are taken as lists and numbers.
        Units are the file's: m, kg, s, rad, N·m/rad.

    Returns
    -------
    Scene
        The validated scene.

    Raises
    ------
    ValueError
        Not a valid scene: the message names the key as a JSON pointer and the reason.
    TypeError
        A value that is not JSON (a set, an object).

    Examples
    --------
    >>> d = posturelab.load_scene("scenes/paper.json").to_dict()
    >>> d["controller"]["kp"] = 8.0
    >>> posturelab.scene_from_dict(d).to_dict()["controller"]["kp"]
    8.0
    """
    return _posturelab.scene_from_dict(d)


def simulate(scene: Scene, controller: str = "feedforward", plant: Optional[str] = None,
             progress: Optional[Callable[[int, int], object]] = None) -> Run:
    """Runs the scene under one controller, exactly as ``posturelab-cli run`` does.

    The arm follows the scene's posture-space path with its time scaling over T seconds in
    N = round(T/dt) control steps, its obstacles watched for collisions. The GIL is released
    while it runs (threads run side by side).

    Parameters
    ----------
    scene : Scene
        The scene to run.
    controller : {"feedforward", "pd", "open-loop", "computed-torque"}, optional
        The control law (default ``"feedforward"``, the paper's eq. 15).
    plant : {"rigid", "box2d"}, optional
        The plant the arm is simulated on (default: the scene's ``simulation.plant``).
    progress : callable, optional
        ``progress(step, steps)``, called every 256 control steps and at the end; an
        exception it raises stops the run and is raised by ``simulate``.

    Returns
    -------
    Run
        Its status, summary (errors in rad and m, torques in N·m) and trace.

    Raises
    ------
    ValueError
        An unknown controller or plant name, or a scene the engine cannot run.
    KeyboardInterrupt
        Ctrl+C: the run is cancelled.

    Examples
    --------
    >>> run = posturelab.simulate(posturelab.load_scene("scenes/paper.json"), "pd")
    >>> run.status, run.steps
    ('collision', 1600)
    >>> run.summary["max_posture_error"]  # rad
    """
    return _posturelab.simulate(scene, controller, plant, progress)


def stability(scene: Scene, controller: Optional[str] = None, plant: Optional[str] = None) -> float:
    """Spectral radius of the scene's sampled closed loop at the start posture.

    The run's ``spectral_radius``: ρ > 1 means small errors grow every control step.

    Parameters
    ----------
    scene : Scene
        The scene (its gains, dt and integrator).
    controller : str, optional
        A controller name (default: the scene's).
    plant : {"rigid", "box2d"}, optional
        The plant (default: the scene's).

    Returns
    -------
    float
        ρ, dimensionless.

    Raises
    ------
    ValueError
        An unknown name, or an arm too large to estimate.

    Examples
    --------
    >>> posturelab.stability(posturelab.load_scene("scenes/paper.json"), "pd")
    """
    return _posturelab.stability(scene, controller, plant)


def retime(scene: Scene, torque_fraction: Optional[float] = None, grid: int = 1000) -> Scene:
    """The scene with the fastest timing of its path that its motors allow, as ``posturelab-cli retime``.

    Time-optimal path parameterization (TOPP-RA on a grid of the path parameter z): the
    feedforward torque stays within ``torque_fraction`` × ``arm.torque_limit`` at every joint and
    the joint speeds within ``arm.speed_limit``, from rest to rest.

    Parameters
    ----------
    scene : Scene
        A scene with ``arm.torque_limit`` [N·m] (and optionally ``arm.speed_limit`` [rad/s]).
    torque_fraction : float, optional
        f in (0, 1]: the share of the torque limit the feedforward may use (default: the
        scene's ``timing.torque_fraction``, 1 when it has none).
    grid : int, optional
        Grid intervals over z (default 1000).

    Returns
    -------
    Scene
        The scene with ``timing: {profile: "time-optimal", torque_fraction: f, duration: T}``,
        T [s] the retimed duration.

    Raises
    ------
    ValueError
        The scene has no limit, f is outside (0, 1], or the path cannot be timed (gravity
        alone needs more than f × the limit somewhere: the message names z and the joint).

    Examples
    --------
    >>> fast = posturelab.retime(posturelab.load_scene("scenes/paper-motors.json"), torque_fraction=0.8)
    >>> posturelab.simulate(fast).summary["duration"]  # s
    """
    return _posturelab.retime(scene, torque_fraction, grid)


def ik(links: int, link_length: float, x: float, y: float, alpha0: float, branch: str = "+",
       exact_tip: bool = False) -> dict[str, Any]:
    """Inverse kinematics of the serpenoid arm (paper eq. 5, 6), as ``posturelab-cli ik``.

    Parameters
    ----------
    links : int
        Number of equal links n (1 … 100000).
    link_length : float
        Length of each link [m]; the curve's length is n · link_length.
    x, y : float
        The tip target [m], base at the origin.
    alpha0 : float
        The curve's start angle α0 [rad], within the reachable range.
    branch : {"+", "-"}, optional
        The branch of the closed form.
    exact_tip : bool, optional
        Correct the closed form so that the links' tip (not the curve's end) is on the target.

    Returns
    -------
    dict
        ``a1``, ``a2``, ``alpha0`` [rad]; ``alpha0_range`` (2,) [rad]; ``q`` (n,) joint angles
        [rad]; ``tip`` and ``curve_end`` (2,) [m]; with exact_tip also ``closed_form``,
        ``posture_shift`` and ``tip_error`` [m].

    Raises
    ------
    ValueError
        A bad arm, or a target out of reach for this alpha0 (the message gives the range).

    Examples
    --------
    >>> posturelab.ik(10, 0.08, 0.45, -0.3, 0.2)["q"].shape
    (10,)
    """
    return _posturelab.ik(links, link_length, x, y, alpha0, branch, exact_tip)


def fk(links: int, link_length: float, posture: Sequence[float]) -> dict[str, Any]:
    """Forward kinematics of a posture (a1, a2, alpha0), as ``posturelab-cli fk``.

    Parameters
    ----------
    links : int
        Number of equal links n.
    link_length : float
        Length of each link [m].
    posture : sequence of 3 floats
        (a1, a2, alpha0) [rad].

    Returns
    -------
    dict
        ``q`` (n,) joint angles [rad], ``joints`` (n+1, 2) joint positions [m], ``tip`` and
        ``curve_end`` (2,) [m].

    Raises
    ------
    ValueError
        A bad arm or a posture that is not 3 finite numbers.

    Examples
    --------
    >>> posturelab.fk(10, 0.08, (0.5, 0.0, 0.6))["joints"].shape
    (11, 2)
    """
    return _posturelab.fk(links, link_length, posture)


def plan(scene: Scene, goal_tip: Optional[Sequence[float]] = None, goal_posture: Optional[Sequence[float]] = None,
         seed: int = 0, time_limit: float = 5.0) -> Scene:
    """Plans a collision-free posture path, as ``posturelab-cli plan --out`` writes it.

    From the scene's first waypoint to a tip position or a posture, with OMPL's RRT-Connect
    (seeded: the same seed gives the same path). The GIL is released; Ctrl+C cancels.

    Parameters
    ----------
    scene : Scene
        The arm, its obstacles and its start (the first waypoint).
    goal_tip : sequence of 2 floats, optional
        The tip's goal (x, y) [m].
    goal_posture : sequence of 3 floats, optional
        The goal posture (a1, a2, alpha0) [rad]; give exactly one of the two goals.
    seed : int, optional
        The planner's seed, 0 … 4294967295.
    time_limit : float, optional
        Planning time [s], > 0.

    Returns
    -------
    Scene
        The scene with the planned waypoints (its unknown keys kept).

    Raises
    ------
    ValueError
        Both or neither goal, a bad seed or time limit, or no path found in time.
    KeyboardInterrupt
        Ctrl+C.

    Examples
    --------
    >>> planned = posturelab.plan(scene, goal_tip=(0.5, 0.3), seed=1)
    """
    return _posturelab.plan(scene, goal_tip, goal_posture, seed, time_limit)


#: Trace and sweep columns that hold whole numbers, and the trace's 0/1 column.
_INTEGER_COLUMNS = ("run", "steps", "contact_links")
_BOOLEAN_COLUMNS = ("collision",)


def _pandas() -> Any:
    try:
        import pandas
    except ImportError as error:
        raise ImportError("posturelab: to_pandas() and trace_frame() need pandas "
                          "(apt-get install python3-pandas, or pip install pandas)") from error
    return pandas


class SweepTable(dict):  # type: ignore[type-arg]
    """The table of a sweep: a dict of equally long NumPy columns, in run order.

    The columns of ``posturelab-cli sweep``'s sweep.csv: ``run`` (int64), one per varied JSON
    pointer (float64 when every value is a number, else str), ``controller``, ``plant``,
    ``status`` (str), ``steps`` (int64), ``max_posture_error``, ``rms_posture_error`` [rad],
    ``max_tip_error``, ``rms_tip_error`` [m], ``max_abs_torque`` [N·m], ``spectral_radius``
    (NaN where not estimated) and ``sim_seconds`` [s] (float64). It pickles as a dict does.

    Examples
    --------
    >>> table = posturelab.sweep(scene, {"/controller/kp": "1:8:4"})
    >>> table["max_posture_error"].argmin()
    """

    @property
    def runs(self) -> int:
        """Number of rows (runs) of the table."""
        return len(self["run"]) if "run" in self else 0

    def to_pandas(self) -> Any:
        """The table as a pandas DataFrame, one row per run, indexed by ``run``.

        Returns
        -------
        pandas.DataFrame
            Numbers as float64, ``steps`` as int64, words (controller, plant, status and
            text axes) as categories.

        Raises
        ------
        ImportError
            When pandas is not installed (the message says how to install it).
        """
        pandas = _pandas()
        columns: dict[str, Any] = {}
        for name, column in self.items():
            if name == "run":
                continue
            if column.dtype.kind in "US":
                columns[name] = pandas.Categorical(column.astype(str))
            else:
                columns[name] = np.asarray(column, dtype=np.int64 if name in _INTEGER_COLUMNS else np.float64)
        index = pandas.Index(np.asarray(self["run"], dtype=np.int64), name="run")
        return pandas.DataFrame(columns, index=index)

    def _repr_html_(self) -> str:
        return _html_table(list(self.keys()), [[_cell(self[name][r]) for name in self] for r in range(self.runs)])


def _cell(value: Any) -> str:
    if isinstance(value, (float, np.floating)):
        return "" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def _html_table(header: Sequence[str], rows: Iterable[Sequence[str]], caption: str = "") -> str:
    """An HTML table whose every text is escaped."""
    parts = ["<table>"]
    if caption:
        parts.append(f"<caption>{html.escape(caption)}</caption>")
    parts.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
    for row in rows:
        parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>")
    parts.append("</table>")
    return "".join(parts)


def _sweep_task(scene: Scene, vary: list[tuple[str, Any]], controller: Any, plant: Optional[str], jobs: int,
                shard: str) -> dict[str, np.ndarray]:
    """One chunk of a sweep on a worker: shard ``K/N`` of the grid (module level: picklable)."""
    return _posturelab.sweep(scene, vary, controller=controller, plant=plant, jobs=jobs, shard=shard)


def _plain_axes(vary: Union[Mapping[str, Any], Iterable[tuple[str, Any]]]) -> list[tuple[str, Any]]:
    """vary as a list of (pointer, SPEC string or list of values), read once."""
    items = vary.items() if isinstance(vary, Mapping) else vary
    axes = []
    for item in items:
        pair = tuple(item)
        if len(pair) != 2:
            raise ValueError("vary: expected {pointer: values} or [(pointer, values), …]")
        pointer, values = pair
        axes.append((pointer, values if isinstance(values, str) else list(values)))
    return axes


def sweep(scene: Scene, vary: Union[Mapping[str, Any], Iterable[tuple[str, Any]]],
          controller: Union[None, str, Sequence[str]] = None, plant: Optional[str] = None, jobs: int = 0,
          shard: Optional[str] = None, progress: Optional[Callable[[int, int], Any]] = None,
          executor: Any = None, chunks: Optional[int] = None) -> SweepTable:
    """Runs a parameter sweep, as ``posturelab-cli sweep`` does, here or on an executor.

    The grid is the product of the value lists, the first pointer varying slowest and the
    controllers fastest; run r is grid point r // controllers under controller r % controllers.

    Parameters
    ----------
    scene : Scene
        The scene every grid point starts from.
    vary : dict or sequence of (str, values)
        JSON pointers of the scene (``"/controller/kp"``) to values: a SPEC string
        (``"a:b:n"``, ``"a:b:n:log"``, ``"v1,v2"``) or a sequence of numbers or words, in the
        units of the scene file (SI: m, kg, s, rad, N·m/rad).
    controller : str or sequence of str, optional
        ``"feedforward"``, ``"pd"``, ``"open-loop"``, ``"computed-torque"``, ``"all"`` or a list
        (default: the scene's).
    plant : str, optional
        ``"rigid"`` or ``"box2d"`` for every run (default: each scene's).
    jobs : int, optional
        Worker threads of each process: 0 = the cores when run here, 1 per task on an executor.
    shard : str, optional
        ``"K/N"``: only the runs r with r mod N = K − 1 (not with ``executor``).
    progress : callable, optional
        ``progress(done, total)`` in runs, about every 50 ms here, after each chunk on an
        executor; an exception it raises stops the sweep and is raised.
    executor : concurrent.futures.Executor-like, optional
        Anything with ``submit(fn, *args)`` returning futures with ``result()`` — a
        ``ProcessPoolExecutor``, a Dask ``distributed.Client`` or its ``get_executor()``. The
        grid is sent in ``chunks`` tasks (shards of the grid); each worker needs ``posturelab``
        importable. The rows come back in run order, equal to the local sweep's.
    chunks : int, optional
        Number of tasks on the executor (default: min(runs, 32)).

    Returns
    -------
    SweepTable
        A dict of NumPy columns in run order (the columns of sweep.csv).

    Raises
    ------
    ValueError
        A pointer that names no key, a value the scene file refuses (the message names the
        pointer and the value), a bad SPEC, controller or shard — before anything runs.
    KeyboardInterrupt
        Ctrl+C (here: the sweep stops; on an executor: the pending chunks are cancelled).

    Examples
    --------
    >>> scene = posturelab.load_scene("scenes/paper.json")
    >>> table = posturelab.sweep(scene, {"/controller/kp": "1:8:16"}, controller="all")
    >>> from concurrent.futures import ProcessPoolExecutor
    >>> with ProcessPoolExecutor(2) as pool:
    ...     same = posturelab.sweep(scene, {"/controller/kp": "1:8:16"}, controller="all", executor=pool)
    """
    axes = _plain_axes(vary)
    if not isinstance(controller, (str, type(None))):
        controller = [str(c) for c in controller]
    if executor is None:
        return SweepTable(_posturelab.sweep(scene, axes, controller=controller, plant=plant, jobs=jobs, shard=shard,
                                            progress=progress))
    if shard is not None:
        raise ValueError("shard: give either shard or executor (the executor's chunks are shards)")
    if jobs < 0:
        raise ValueError("jobs: must be ≥ 0 (0 = the cores)")
    runs = _posturelab._sweep_runs(scene, axes, controller=controller, plant=plant)
    if chunks is None:
        chunks = min(runs, 32)
    if not isinstance(chunks, int) or isinstance(chunks, bool) or not 1 <= chunks <= max(runs, 1):
        raise ValueError(f"chunks: must be an integer in 1 … {max(runs, 1)} (the runs), got {chunks!r}")
    futures = [executor.submit(_sweep_task, scene, axes, controller, plant, jobs or 1, f"{k}/{chunks}")
               for k in range(1, chunks + 1)]
    parts: list[dict[str, np.ndarray]] = []
    try:
        done = 0
        for future in futures:
            part = future.result()
            parts.append(part)
            done += len(part["run"])
            if progress is not None:
                progress(done, runs)
    except BaseException:
        for future in futures:
            future.cancel()
        raise
    names = list(parts[0])
    order = np.argsort(np.concatenate([part["run"] for part in parts]), kind="stable")
    return SweepTable({name: np.concatenate([part[name] for part in parts])[order] for name in names})


def _run_repr_html(self: Run) -> str:
    summary = self.summary
    rows = [[str(key), _cell(value)] for key, value in summary.items()]
    caption = f"posturelab.Run {self.controller} on {self.plant}: {self.status}, {self.steps} steps"
    if self.message:
        caption += f" ({self.message})"
    return _html_table(["summary", "value"], rows, caption)


def _run_trace_frame(self: Run) -> Any:
    """The trace as a pandas DataFrame, one row per control step, columns as in trace CSV files.

    Returns
    -------
    pandas.DataFrame
        A copy of the trace: ``collision`` as bool, ``contact_links`` as int64, every other
        column float64 (SI units: t [s], angles [rad], positions [m], torques [N·m],
        contact_force [N]).

    Raises
    ------
    ImportError
        When pandas is not installed.
    """
    pandas = _pandas()
    trace = self.trace
    columns: dict[str, Any] = {}
    for c, name in enumerate(self.columns):
        if name in _BOOLEAN_COLUMNS:
            columns[name] = trace[:, c] != 0.0
        elif name in _INTEGER_COLUMNS:
            columns[name] = trace[:, c].astype(np.int64)
        else:
            columns[name] = trace[:, c].copy()
    return pandas.DataFrame(columns)


def _run_plot(self: Run, figure: Any = None) -> Any:
    """Draws the paper's Fig. 6 and Fig. 7 panels of this run with matplotlib.

    Fig. 6: the nominal joint torques tau_ff and the torque inputs tau [N·m] against t [s];
    Fig. 7: the path-tracking errors, posture error [rad] and tip error [m], against t [s].

    Parameters
    ----------
    figure : matplotlib.figure.Figure, optional
        The figure to draw into (cleared first); default: a new one.

    Returns
    -------
    matplotlib.figure.Figure
        The figure with three axes (tau_ff, tau, errors).

    Raises
    ------
    ImportError
        When matplotlib is not installed (the message says how to install it).
    """
    try:
        import matplotlib.figure
    except ImportError as error:
        raise ImportError("posturelab: Run.plot() needs matplotlib "
                          "(apt-get install python3-matplotlib, or pip install matplotlib)") from error
    if figure is None:
        figure = matplotlib.figure.Figure(figsize=(7.0, 8.0))
    else:
        figure.clear()
    trace, columns = self.trace, self.columns
    t = trace[:, columns.index("t")]
    links = sum(1 for name in columns if name.startswith("tau_ff_"))
    nominal, inputs, errors = figure.subplots(3, 1, sharex=True)
    for i in range(1, links + 1):
        nominal.plot(t, trace[:, columns.index(f"tau_ff_{i}")], lw=0.8, label=f"joint {i}")
        inputs.plot(t, trace[:, columns.index(f"tau_{i}")], lw=0.8, label=f"joint {i}")
    nominal.set_ylabel("τ_ff [N·m]")
    nominal.set_title(f"Fig. 6: nominal torques τ_ff and inputs τ ({self.controller} on {self.plant})")
    inputs.set_ylabel("τ [N·m]")
    if links <= 12:
        nominal.legend(fontsize="x-small", ncol=2, loc="upper right")
    errors.plot(t, trace[:, columns.index("posture_error")], label="posture error [rad]")
    errors.plot(t, trace[:, columns.index("tip_error")], label="tip error [m]")
    errors.set_title("Fig. 7: path-tracking errors")
    errors.set_xlabel("t [s]")
    errors.set_ylabel("error")
    errors.legend(fontsize="small")
    figure.tight_layout()
    return figure


def _scene_repr_html(self: Scene) -> str:
    d = self.to_dict()
    rows: list[list[str]] = []

    def flatten(prefix: str, value: Any) -> None:
        if isinstance(value, dict):
            for key, item in value.items():
                flatten(f"{prefix}/{key}", item)
        elif isinstance(value, list) and len(value) > 6:
            rows.append([prefix, f"[{len(value)} items]"])
        else:
            rows.append([prefix, _cell(value) if not isinstance(value, (list, dict)) else str(value)])

    for section in ("arm", "path", "controller", "simulation"):
        if section in d:
            flatten(f"/{section}", d[section])
    rows.append(["/obstacles", f"{len(d.get('obstacles', []))} obstacles"])
    return _html_table(["parameter", "value"], rows, f"posturelab.Scene '{self.name}': {self.links} links")


Run._repr_html_ = _run_repr_html  # type: ignore[attr-defined]
Run.trace_frame = _run_trace_frame  # type: ignore[attr-defined]
Run.plot = _run_plot  # type: ignore[attr-defined]
Scene._repr_html_ = _scene_repr_html  # type: ignore[attr-defined]
