"""Shared by the Python tests: where the source tree and the polyform binary are (ctest sets
POLYFORM_SOURCE_DIR and POLYFORM_BINARY, and PYTHONPATH to build/python)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("POLYFORM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("POLYFORM_BINARY", SOURCE_DIR / "build" / "polyform"))


def config(name: str) -> pathlib.Path:
    return SOURCE_DIR / "configs" / f"{name}.json"


def config_doc(name: str, **sections) -> dict:
    """configs/<name>.json with sections merged over it (one level deep), as a dict."""
    doc = json.loads(config(name).read_text())
    for key, patch in sections.items():
        doc.setdefault(key, {}).update(patch)
    return doc


def cli(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([str(BINARY), *args], cwd=cwd, capture_output=True, text=True, check=False)


@pytest.fixture
def source_dir() -> pathlib.Path:
    return SOURCE_DIR
