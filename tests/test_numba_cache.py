"""The compiled kernels' cache folder: numba's own choice unless it has nowhere to write."""

import os
from pathlib import Path

from ftsizing.controllability import _numba_cache


def test_an_explicit_cache_dir_is_kept(monkeypatch, tmp_path):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert _numba_cache.ensure_cache_dir() is None


def test_writable_places_leave_numba_alone(monkeypatch, tmp_path):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setattr(_numba_cache, "_writable", lambda path: True)
    assert _numba_cache.ensure_cache_dir() is None


def test_nowhere_to_write_falls_back_to_a_user_temp_folder(monkeypatch, tmp_path):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setattr(_numba_cache, "_writable", lambda path: False)
    monkeypatch.setattr(_numba_cache.tempfile, "gettempdir", lambda: str(tmp_path))
    folder = _numba_cache.ensure_cache_dir()
    assert folder is not None and Path(folder).is_dir() and Path(folder).parent == tmp_path
    assert os.environ["NUMBA_CACHE_DIR"] == folder  # monkeypatch restores it afterwards
