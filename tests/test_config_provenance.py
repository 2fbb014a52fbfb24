"""Provenance records and JSON sidecars (seakeeping.io.provenance)."""

import hashlib
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import seakeeping
from seakeeping.diagnostics import Diagnostic
from seakeeping.io import provenance as prov


def test_config_hash_depends_on_values_not_on_key_order():
    a = {"hull": "x", "entry": {"kg": 0.05, "kyy": 0.4}, "global": {"g": 9.81}}
    b = {"global": {"g": 9.81}, "entry": {"kyy": 0.4, "kg": 0.05}, "hull": "x"}
    assert prov.config_hash(a) == prov.config_hash(b)
    b["entry"]["kg"] = 0.06
    assert prov.config_hash(a) != prov.config_hash(b)
    assert len(prov.config_hash(a)) == 64  # SHA-256, hex


def test_file_checksum_is_sha256_of_the_bytes(tmp_path):
    path = tmp_path / "offsets.csv"
    path.write_bytes(b"z,0.0\n0.0,0.1\n")
    assert prov.file_sha256(path) == hashlib.sha256(b"z,0.0\n0.0,0.1\n").hexdigest()


def test_record_has_version_commit_hash_inputs_and_date(tmp_path):
    path = tmp_path / "input.csv"
    path.write_text("1\n")
    record = prov.provenance({"hull": "x"}, [path])
    assert record["version"] == seakeeping.__version__
    assert record["config_hash"] == prov.config_hash({"hull": "x"})
    assert record["inputs"] == [{"path": str(path), "sha256": prov.file_sha256(path)}]
    assert record["created_utc"].endswith("+00:00")
    # this test runs in the repository's checkout, or from an unpacked copy without git
    assert record["git_commit"] is None or len(record["git_commit"]) == 40


def test_git_state_outside_a_checkout_is_none(tmp_path):
    assert prov.git_state(tmp_path) == (None, None)


def test_sidecar_is_valid_json_with_numpy_nan_and_diagnostics(tmp_path):
    path = tmp_path / "sub" / "rao.json"
    payload = {
        "froude": np.float64(0.285),
        "omega": np.array([1.0, 2.0]),
        "bad": float("nan"),
        "diagnostics": [Diagnostic("lewis_fallback", "section 41: sigma 1.2 > 1", {"section": 41})],
    }
    prov.write_json(path, payload)
    text = path.read_text()
    data = json.loads(text)  # strict JSON: no NaN tokens
    assert "NaN" not in text
    assert data == {
        "froude": 0.285,
        "omega": [1.0, 2.0],
        "bad": None,
        "diagnostics": [{"kind": "lewis_fallback", "message": "section 41: sigma 1.2 > 1", "where": {"section": 41}}],
    }
    assert list(path.parent.iterdir()) == [path]  # the temporary file was renamed, none left


def test_git_state_of_an_untracked_folder_inside_a_checkout_is_none(tmp_path):
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    repo = tmp_path / "repo"
    (repo / "venv").mkdir(parents=True)
    (repo / "tracked.txt").write_text("x\n")
    env = {"GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t", "GIT_COMMITTER_NAME": "t", "GIT_COMMITTER_EMAIL": "t@t"}
    for args in (["init", "-q"], ["add", "tracked.txt"], ["commit", "-q", "-m", "x"]):
        subprocess.run(["git", *args], cwd=repo, check=True, env={**os.environ, **env})
    commit, dirty = prov.git_state(repo)
    assert len(commit) == 40 and dirty is False
    assert prov.git_state(repo / "venv") == (None, None)  # like a package installed in .venv/
    (repo / "tracked.txt").write_text("y\n")
    assert prov.git_state(repo) == (commit, True)


def test_broken_sidecar_error_names_file_line_and_column(tmp_path):
    path = tmp_path / "fn-0.285.json"
    path.write_text('{\n  "hull": "amecrc-01",\n  "froude": \n')  # cut short after a key
    with pytest.raises(ValueError, match=r"fn-0\.285\.json: line 4, column 1: not valid JSON"):
        prov.read_json(path)


def test_source_digest_follows_the_package_files_not_bytecode_or_editor_files(tmp_path, monkeypatch):
    """The workflow's seakeeping_source param: an edited module or template changes it; compiled
    bytecode and an editor's hidden swap file do not (they would rerun every job for nothing)."""
    package = tmp_path / "seakeeping"
    (package / "report" / "templates").mkdir(parents=True)
    (package / "__init__.py").write_text("x = 1\n", encoding="utf-8")
    (package / "report" / "templates" / "page.html.j2").write_text("<p>{{ x }}</p>\n", encoding="utf-8")
    monkeypatch.setattr(prov, "_PACKAGE_DIR", package)
    first = prov.source_digest()
    (package / "__pycache__").mkdir()
    (package / "__pycache__" / "__init__.cpython-311.pyc").write_bytes(b"\x00bytecode")
    (package / "report" / ".page.html.j2.swp").write_bytes(b"swap")
    assert prov.source_digest() == first
    (package / "report" / "templates" / "page.html.j2").write_text("<p>{{ x }}!</p>\n", encoding="utf-8")
    assert prov.source_digest() != first
    (package / "report" / "templates" / "page.html.j2").write_text("<p>{{ x }}</p>\n", encoding="utf-8")
    assert prov.source_digest() == first
    (package / "report" / "templates" / "page.html.j2").rename(package / "report" / "templates" / "other.html.j2")
    assert prov.source_digest() != first  # the paths count too
