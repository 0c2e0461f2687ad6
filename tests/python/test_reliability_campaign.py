"""Campaign folders that cannot be corrupted or mixed silently, and spec bounds checked up front.

An adversary's view of ``run_campaign(out=...)``: a second writer, flipped bits, a stray copy,
a lost manifest with another spec, a damaged file, absurd run counts and options that only the
real runs would refuse."""

import subprocess
import sys
import textwrap

import pandas as pd
import pytest
from visualservo import campaign as C


def tiny_spec(**head):
    campaign = {"name": "tiny", "seed": 3, "seeds": 4, "chunk_size": 2, "schemes": ["ibvs"]}
    campaign.update(head)
    return {
        "campaign": campaign,
        "options": {"max_time": 5.0, "tolerance_translation": 1e-3},
        "tasks": {
            "near": {
                "kind": "random",
                "around": "table1",
                "angle_deg": [5.0, 20.0],
                "distance_m": [0.02, 0.05],
                "margin_px": 5.0,
            }
        },
        "perturbations": {"focal": {"kind": "focal_length", "levels": [0.0, 0.1]}},
    }


@pytest.fixture(scope="module")
def reference():
    """The frame of an uninterrupted in-memory run."""
    return C.run_campaign(C.Campaign(tiny_spec()), progress=False)


def chunk_files(out):
    return sorted((out / "chunks").glob("runs-*.parquet"))


def test_a_second_writer_gets_a_clear_error(tmp_path, reference):
    out = tmp_path / "out"
    out.mkdir()
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            textwrap.dedent(
                f"""
                import fcntl, os, sys
                f = open({str(out / ".lock")!r}, "a+")
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
                f.write(str(os.getpid())); f.flush()
                print("locked", flush=True)
                sys.stdin.read()
                """
            ),
        ],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(
            ValueError, match=f"being written by another process \\(pid {holder.pid}\\)"
        ):
            C.run_campaign(tiny_spec(), out, progress=False)
        assert chunk_files(out) == []  # nothing written beside the other writer
    finally:
        holder.communicate("")
    # Once the other writer is gone the folder is free.
    frame = C.run_campaign(tiny_spec(), out, progress=False)
    pd.testing.assert_frame_equal(frame, reference)


def test_each_chunk_carries_the_spec_digest_and_a_recorded_checksum(tmp_path):
    import pyarrow.parquet as pq

    out = tmp_path / "out"
    campaign = C.Campaign(tiny_spec())
    C.run_campaign(campaign, out, progress=False)
    files = chunk_files(out)
    assert len(files) == 4
    sums = C._read_checksums(out)
    for f in files:
        meta = pq.read_schema(f).metadata
        assert meta[b"visualservo.campaign_digest"].decode() == campaign.digest
        assert sums[f.name] == C._sha256(f)


def test_flipped_bits_in_a_chunk_are_refused_naming_the_file(tmp_path):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    victim = chunk_files(out)[1]
    data = bytearray(victim.read_bytes())
    for k in (len(data) // 3, len(data) // 3 + 7, len(data) // 2):
        data[k] ^= 0x24
    victim.write_bytes(bytes(data))
    with pytest.raises(ValueError, match=f"{victim.name} is corrupted"):
        C.run_campaign(tiny_spec(), out, progress=False)


def test_a_damaged_file_without_a_checksum_is_named_not_an_oserror(tmp_path):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    victim = chunk_files(out)[0]
    victim.write_bytes(victim.read_bytes()[: len(victim.read_bytes()) // 2])
    (out / "chunks.sha256").unlink()
    with pytest.raises(ValueError, match=victim.name):
        C.run_campaign(tiny_spec(), out, progress=False)


def test_a_stray_copy_in_chunks_is_never_read(tmp_path, reference):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    first = chunk_files(out)[0]
    (first.parent / (first.stem + " (copy).parquet")).write_bytes(first.read_bytes())
    (first.parent / "notes.parquet").write_bytes(first.read_bytes())
    again = C.run_campaign(tiny_spec(), out, progress=False)
    pd.testing.assert_frame_equal(again, reference)
    assert len(again) == C.Campaign(tiny_spec()).n_runs


def test_a_lost_manifest_does_not_let_another_spec_adopt_the_runs(tmp_path):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    (out / "campaign.json").unlink()
    other = tiny_spec(seed=4)  # the same run numbers, other runs
    with pytest.raises(ValueError, match="another campaign spec"):
        C.run_campaign(other, out, progress=False)


def test_a_chunk_written_but_not_recorded_is_recomputed_and_said(tmp_path, reference):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    lines = (out / "chunks.sha256").read_text().splitlines()
    (out / "chunks.sha256").write_text("\n".join(lines[:-1]) + "\n" + lines[-1][:20])  # torn
    with pytest.warns(RuntimeWarning, match="never recorded"):
        again = C.run_campaign(tiny_spec(), out, progress=False)
    pd.testing.assert_frame_equal(again, reference)


def test_overlapping_chunks_are_refused(tmp_path):
    out = tmp_path / "out"
    C.run_campaign(tiny_spec(), out, progress=False)
    # A chunk of runs 0..2 next to runs-0..1 and runs-2..3 (a writer with another chunk size
    # before the lock existed): recorded, intact, and still refused.
    files = chunk_files(out)
    both = pd.concat([pd.read_parquet(files[0]), pd.read_parquet(files[1])]).iloc[:3]
    digest = C.Campaign(tiny_spec()).digest
    name = C._chunk_name(0, 2)
    columns = {c: both[c].reset_index(drop=True) for c in C.RESULT_COLUMNS}
    C._append_checksum(out, name, C._write_chunk(columns, out / "chunks", name, digest))
    with pytest.raises(ValueError, match="hold the same runs"):
        C.run_campaign(tiny_spec(), out, progress=False)


def test_a_run_count_that_cannot_be_stored_is_refused_up_front(tmp_path):
    with pytest.raises(ValueError, match="campaign.seeds: gives 2,000,000,000,000 runs"):
        C.Campaign(tiny_spec(seeds=10**12))
    with pytest.raises(ValueError, match="campaign.seeds"):
        C.run_campaign(tiny_spec(seeds=10**12), tmp_path / "o", progress=False)
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_the_spec_check_uses_the_real_max_time():
    spec = tiny_spec()
    spec["options"]["max_time"] = 1e9
    with pytest.raises(ValueError, match="options.max_time"):
        C.Campaign(spec)


def test_an_option_of_the_wrong_type_names_its_key():
    spec = tiny_spec()
    spec["options"]["gain"] = "fast"
    with pytest.raises(ValueError, match="options.gain"):
        C.Campaign(spec)


def test_cli_user_errors_are_one_line_and_exit_2(tmp_path, capsys):
    from visualservo.cli import main

    spec = tmp_path / "spec.toml"
    spec.write_text(
        "[campaign]\nschemes = ['ibvs']\nseeds = 1\n[tasks.t]\nkind = 'benchmark'\n"
        "benchmark = 'table1'\n"
    )
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    cases = [
        ["campaign", str(tmp_path / "missing.toml"), "--out", str(tmp_path / "o1")],
        ["campaign", str(tmp_path), "--out", str(tmp_path / "o2")],
        ["campaign", str(spec), "--out", str(a_file), "--no-progress"],
    ]
    for argv in cases:
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert "error:" in err and "Traceback" not in err, argv
    gain = tmp_path / "gain.toml"
    gain.write_text(spec.read_text() + "[options]\ngain = 'fast'\n")
    assert main(["campaign", str(gain), "--out", str(tmp_path / "o3")]) == 2
    assert "options.gain" in capsys.readouterr().err
