# SPDX-License-Identifier: GPL-3.0-or-later
"""Every public name of posturelab, used the way its stubs (posturelab/__init__.pyi) say: this file
is checked by mypy --strict (ctest test_python_types) and run by pytest, so the stubs and the
package agree in both directions — and every public function and class has a NumPy-style
docstring (Parameters/Returns or Attributes, Examples)."""
import ast
import concurrent.futures
import copy
import inspect
import os
import pathlib
import pickle
import re
from typing import Any

import numpy as np
import numpy.typing as npt

import posturelab

SCENES = pathlib.Path(os.environ.get("POSTURELAB_SCENES_DIR", pathlib.Path(__file__).resolve().parents[2] / "scenes"))
STUB = pathlib.Path(posturelab.__file__).with_name("__init__.pyi")


def use_every_name() -> None:
    version: str = posturelab.__version__
    scene: posturelab.Scene = posturelab.load_scene(SCENES / "paper.json")
    again: posturelab.Scene = posturelab.scene_from_dict(scene.to_dict())
    assert again == scene and copy.copy(scene) == copy.deepcopy(scene) == pickle.loads(pickle.dumps(scene))
    name: str = scene.name
    links: int = scene.links
    text: str = scene.to_json()
    html: str = scene._repr_html_()
    run: posturelab.Run = posturelab.simulate(scene, "feedforward", plant=None, progress=lambda done, total: None)
    trace: npt.NDArray[np.float64] = run.trace
    columns: list[str] = run.columns
    summary: dict[str, Any] = run.summary
    described = (run.status, run.controller, run.plant, run.steps, run.message, run._repr_html_())
    rho: float = posturelab.stability(scene, "pd")
    solution: dict[str, Any] = posturelab.ik(links, 0.08, 0.45, -0.3, 0.2, branch="+", exact_tip=True)
    posture: dict[str, Any] = posturelab.fk(links, 0.08, [0.5, 0.0, 0.6])
    planned: posturelab.Scene = posturelab.plan(scene, goal_tip=(0.45, 0.35), seed=1, time_limit=5.0)
    fastest: posturelab.Scene = posturelab.retime(posturelab.load_scene(SCENES / "paper-motors.json"),
                                                  torque_fraction=0.8, grid=200)
    table: posturelab.SweepTable = posturelab.sweep(scene, {"/controller/kp": "2:4:2"}, controller=["pd"], jobs=1)
    with concurrent.futures.ProcessPoolExecutor(1) as pool:
        same = posturelab.sweep(scene, [("/controller/kp", [2.0, 4.0])], controller="pd", executor=pool, chunks=2)
    assert np.array_equal(same["max_tip_error"], table["max_tip_error"]) and same.runs == table.runs == 2
    frame = table.to_pandas()
    steps = run.trace_frame()
    figure = run.plot()
    assert version and name and text and html and trace.shape[1] == len(columns) and summary and described
    assert rho > 0 and solution["q"].shape == (links,) and posture["joints"].shape == (links + 1, 2)
    assert fastest.links == links and posturelab.simulate(fastest).summary["duration"] < 8.0
    assert planned.links == links and len(frame) == 2 and len(steps) == run.steps + 1 and figure is not None
    assert table._repr_html_().startswith("<table>")


def test_every_public_name_works_as_the_stubs_say() -> None:
    use_every_name()


def stub_names() -> dict[str, set[str]]:
    """The stub's public names: module level under "", each class's members under its name."""
    tree = ast.parse(STUB.read_text())
    names: dict[str, set[str]] = {"": set()}
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            names[""].add(node.name)
            names[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.FunctionDef):
            names[""].add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.target.id != "__all__":
            names[""].add(node.target.id)
    return names


def test_the_stubs_name_what_the_package_has() -> None:
    stub = stub_names()
    assert stub[""] == set(posturelab.__all__)
    for cls in (posturelab.Scene, posturelab.Run, posturelab.SweepTable):
        public = {n for n in vars(cls) if not n.startswith("_") or n in ("_repr_html_", "__getstate__", "__setstate__")}
        declared = {n for n in stub[cls.__name__] if not n.startswith("__") or n in ("__getstate__", "__setstate__")}
        assert declared <= public | set(dir(cls)), (cls.__name__, declared - public)
        assert public <= stub[cls.__name__], (cls.__name__, public - stub[cls.__name__])


def test_every_function_and_class_has_a_numpy_docstring() -> None:
    for name in posturelab.__all__:
        obj = getattr(posturelab, name)
        if name == "__version__":
            continue
        doc = inspect.getdoc(obj) or ""
        assert "Examples\n--------" in doc, name
        if inspect.isclass(obj):
            assert "Attributes\n----------" in doc or "Returns\n-------" in (inspect.getdoc(obj.to_pandas) or ""), name
        else:
            for section in ("Parameters\n----------", "Returns\n-------", "Raises\n------"):
                assert section in doc, (name, section)
            for parameter in inspect.signature(obj).parameters:
                assert re.search(rf"^(\w+, )*{parameter}(, \w+)* :", doc, re.MULTILINE), (name, parameter)
    for method in (posturelab.Run.trace_frame, posturelab.Run.plot, posturelab.SweepTable.to_pandas,
                   posturelab.Scene.to_dict, posturelab.Scene.save):
        doc = inspect.getdoc(method) or ""
        assert "Returns\n-------" in doc or "Parameters\n----------" in doc, method


def test_help_of_simulate_reads_like_numpy() -> None:
    doc = posturelab.simulate.__doc__ or ""
    assert posturelab.simulate.__module__ == "posturelab" and posturelab.Run.__module__ == "posturelab"
    assert str(inspect.signature(posturelab.simulate)).startswith("(scene: 'Scene', controller: 'str' = 'feedforward'")
    assert doc.index("Parameters") < doc.index("Returns") < doc.index("Raises") < doc.index("Examples")
