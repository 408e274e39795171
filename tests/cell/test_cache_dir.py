"""The cell's folder for generated files (URDFs) never stops a run: an unwritable $IRAS_CACHE
falls back to the temp dir."""

import errno
import tempfile

from iras.cell import scene


def test_a_cache_under_a_file_falls_back_to_the_temp_dir(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("x")
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path / "file"))
    assert scene.cache_dir() == scene.Path(tempfile.gettempdir()) / "iras-cache"


def test_a_read_only_cache_falls_back_to_the_temp_dir(tmp_path, monkeypatch):
    real = tempfile.TemporaryFile

    def refuse(*a, dir=None, **k):
        if str(dir).startswith(str(tmp_path)):
            raise PermissionError(errno.EACCES, "Permission denied", str(dir))
        return real(*a, dir=dir, **k)

    monkeypatch.setattr(tempfile, "TemporaryFile", refuse)
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path))
    assert scene.cache_dir() != tmp_path


def test_a_writable_cache_is_used(tmp_path, monkeypatch):
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path / "c"))
    assert scene.cache_dir() == tmp_path / "c"
