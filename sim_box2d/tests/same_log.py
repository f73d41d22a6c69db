# SPDX-License-Identifier: Apache-2.0
"""The walks of sim_box2d are the same bit for bit as before the outside-controller API.

    python3 sim_box2d/tests/same_log.py SIM_BOX2D [--print]

Runs the binary for each case below (8 s), hashes the streamed log CSV (every float the
sim holds, at 9 significant digits) and the summary (timings and the model's path left
out), and compares with the SHA-256s recorded from the binary of main without the API
(commit d1ea1f7, where libcpg's controller stepped Box2D directly; the same hashes as this
branch's binary). Exit 1 on any difference; --print prints the hashes instead (how they were
recorded). A change of libcpg's numerics on purpose changes the walks: then record the hashes
again from the binary of the main that has it, before the plant is touched.
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile

# case -> (options, log sha256, summary sha256)
CASES = {
    "default": ([], "a44247c8bbac5ad8ab0df5dd36f454089a6d090d41b2cbba1d37d43b84c53251",
                "facbfb3a3bf6053f0c671f6367206b8843ab4884e77975ba5e2c668b83121671"),
    "push": (["--push", "1.0", "--push-time", "3", "--push-phase", "1.0"],
             "28b11167d540bbe0324425d40bbdc77863537ccb031aa4cfc7413fb8d160b66c", "b3fbeda59f491306c5d32b47b4eeb0ea2aa0926c6731e1c3d28675f29d400a3c"),
    "pushback": (["--push", "-2.0", "--push-time", "2.5"],
                 "8cb257ef650613010d631de10421dcb57c68efd1a0c83a6c98b85cc35f5943df", "10772fa2a760a0e215b0b4310045e0b091bce1069d9f24161f6607cac0e6c638"),
    "penalty": (["--contact", "penalty"],
                "141ae24e4ebb494a21d312c19109bd3318121e91e3183b802b7e8821a8cb2dd5", "9621f0d1420e18e6529e366f1c117495c9f14bbd7c92fc5d7de8ce1e2406cf1a"),
    "torque_free": (["--actuation", "torque", "--torso", "free"],
                    "cceab0ccd30dbfc9f82ab0b38ca51139d22a1de015f655b7219be6a148efffa0", "3529d40f400ba52370133bdf7edca55118c654edd7618fd8bf7bfdd190a6affa"),
    "slope": (["--slope", "5", "--terrain-at", "0.5"],
              "d489df03ece78fd575e39965605bddd0516d47ee1407f53cd51fafcc64d5b694", "f9d726689a7e3dc7c3907f8ab5b7f819c8cc9e132c7e41cc070e4a5c10f538a8"),
    "rough": (["--rough", "0.01", "--terrain-at", "0.3", "--terrain-seed", "3"],
              "fbe8d87ae913b51de2d2069d45be22f5ff5b4c651653b5329d55569dcda316c3", "b11ba9932eec165ac8073355cdcef604f2f58c2208debf006e4d9b6d63f5a10e"),
    "paper": (["--paper"], "f0339441f17715a2ad096886467336beafdc8bf88482de212d02ee6590e01219",
              "b1855fb17a9630122ce864ef043cad9d8b32e767a835c6d6329d73ad45f06401"),
    "sensors": (["--angle-noise", "0.01", "--contact-chatter", "1", "--seed", "4"],
                "7dbe6f9ef1ab0c2e679119ab5b9c93ee07c81b28938dcbaf49cd4035aca70f78", "09e87669fa8ebe1c65342e2d1c779cc829f372e8b47ed4afa9314e9f701577ee"),
}
TIMING = ("wall_time_s", "cpu_time_s", "realtime_factor", "realtime_factor_cpu")
# summary keys added after the reference was recorded (absent from it)
ADDED = ("external_impulses", "external_force_ticks")


def summary_hash(path):
    s = json.load(open(path))
    for k in TIMING + ADDED:
        s.pop(k, None)
    s.get("model", {}).pop("file", None)
    return hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()


def main(binary, show):
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, (opts, log_ref, sum_ref) in CASES.items():
            log = os.path.join(tmp, name + ".csv")
            summ = os.path.join(tmp, name + ".json")
            subprocess.run([binary, "--duration", "8", "--quiet", "--log", log, "--summary",
                            summ] + opts, check=True, stdout=subprocess.DEVNULL)
            got_log = hashlib.sha256(open(log, "rb").read()).hexdigest()
            got_sum = summary_hash(summ)
            if show:
                print('"%s": log %s summary %s' % (name, got_log, got_sum))
                continue
            ok = got_log == log_ref and got_sum == sum_ref
            bad += not ok
            print("same_log: %-12s %s" % (name, "same" if ok else
                                           "DIFFERS: log %s summary %s" % (got_log, got_sum)))
    if not show:
        print("same_log: %d of %d walks differ" % (bad, len(CASES)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], "--print" in sys.argv[2:]))
