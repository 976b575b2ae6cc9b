"""source_files.code_of: the files a module runs, read from its imports along every
chain; what the Snakefile's rules take as their code, so that a module a scene comes to
import reruns that scene's runs."""

import pytest

from awjpipe.source_files import code_digest, code_of


def _tree(root, modules):
    for name, text in modules.items():
        path = root.joinpath(*name.split(".")[1:]).with_suffix(".py")
        path.parent.mkdir(parents=True, exist_ok=True)
        (path.parent / "__init__.py").touch()
        path.write_text(text)


def test_a_module_a_scene_comes_to_import_is_in_its_code(tmp_path):
    _tree(tmp_path, {
        "awjpipe.scenes.jet": "from awjpipe.sph import solver\n",
        "awjpipe.scenes.other": "",
        "awjpipe.sph.solver": "import math\nfrom awjpipe.sph.kernels import w\n",
        "awjpipe.sph.kernels": "def w():\n    from awjpipe import checks\n",
        "awjpipe.checks": "",
    })
    before = code_of("awjpipe.scenes.jet", src=tmp_path)
    assert before == ["src/awjpipe/checks.py", "src/awjpipe/scenes/jet.py",
                      "src/awjpipe/sph/kernels.py", "src/awjpipe/sph/solver.py"]
    _tree(tmp_path, {"awjpipe.scenes.helper": "",
                     "awjpipe.scenes.jet": "from awjpipe.sph import solver\n"
                                           "from awjpipe.scenes.helper import spray\n"})
    assert code_of("awjpipe.scenes.jet", src=tmp_path) == sorted(
        before + ["src/awjpipe/scenes/helper.py"])


def test_a_script_starts_the_chain_and_a_wrong_start_is_refused(tmp_path):
    _tree(tmp_path, {"awjpipe.io.atomic": ""})
    script = tmp_path / "bench.py"
    script.write_text("from awjpipe.io.atomic import write_json\n")
    assert code_of(str(script), src=tmp_path) == [str(script), "src/awjpipe/io/atomic.py"]
    with pytest.raises(ValueError, match="awjpipe.nothing"):
        code_of("awjpipe.nothing", src=tmp_path)


def test_one_scene_does_not_depend_on_the_others():
    """The scenes' package __init__ imports every scene; a scene's own imports do not
    reach it, so an edit to one scene reruns that scene alone."""
    code = code_of("awjpipe.scenes.verification.jh2_point")
    assert "src/awjpipe/scenes/verification/jh2_point.py" in code
    assert "src/awjpipe/materials/jh2.py" in code
    assert not {"src/awjpipe/scenes/production/awj.py", "src/awjpipe/scenes/__init__.py"} & set(code)
    awj = code_of("awjpipe.scenes.production.awj")
    assert {"src/awjpipe/scenes/parts/inlet.py", "src/awjpipe/scenes/parts/outflow.py",
            "src/awjpipe/scenes/parts/arrivals.py", "src/awjpipe/sph/equations.py"} <= set(awj)


def test_a_benchmark_takes_the_benchmark_helpers_it_imports(tmp_path):
    """benchmarks/ is a package beside src/: a suite script's code includes the helper
    modules it imports (benchmarks.<name>) and the awjpipe files behind them."""
    src = tmp_path / "src" / "awjpipe"
    _tree(src, {"awjpipe.sph.solver": ""})
    bench = tmp_path / "benchmarks"
    (bench / "suite").mkdir(parents=True)
    (bench / "__init__.py").touch()
    (bench / "suite" / "__init__.py").touch()
    (bench / "block.py").write_text("from awjpipe.sph.solver import Solver\n")
    (bench / "unused.py").write_text("")
    script = bench / "suite" / "speed.py"
    script.write_text("def main():\n    from benchmarks.block import make\n")
    assert code_of(str(script), src=src) == sorted(["benchmarks/block.py", str(script),
                                                    "src/awjpipe/sph/solver.py"])


def test_the_code_digest_changes_with_the_code_and_not_with_a_comment(tmp_path):
    (tmp_path / "pkg").mkdir()
    module = tmp_path / "pkg" / "term.py"
    module.write_text("def rate(x):\n    return 2.0 * x\n")
    before = code_digest.__wrapped__(tmp_path / "pkg")
    module.write_text("def rate(x):   # a comment\n\n    return 2.0 * x\n")
    assert code_digest.__wrapped__(tmp_path / "pkg") == before
    module.write_text("def rate(x):\n    return 2.0000000000000004 * x\n")
    assert code_digest.__wrapped__(tmp_path / "pkg") != before
