# SPDX-License-Identifier: Apache-2.0
"""The walks of sim_box2d are the same bit for bit as before the outside-controller API.

    python3 sim_box2d/tests/same_log.py SIM_BOX2D [--print]

Runs the binary for each case below (8 s), hashes the streamed log CSV (every float the
sim holds, at 9 significant digits) and the summary (timings and the model's path left
out), and compares with the SHA-256s recorded from the binary of main before the API was
added (commit fcd523f, where libcpg's controller stepped Box2D directly). Exit 1 on any
difference; --print prints the hashes instead (how they were recorded).
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile

# case -> (options, log sha256, summary sha256)
CASES = {
    "default": ([], "9298774c454554e692a0af6a4b2e5afbd22ddbf874e9f66af92a2e140fc55125",
                "4703c641d1567d83f5c49ec1a4fe3c6856b9e207e120469ff3077d5e2e770ce5"),
    "push": (["--push", "1.0", "--push-time", "3", "--push-phase", "1.0"],
             "c51f24a91c963c98c11ea44a310571deb3e501ecd31491ef5ce049137434060b", "a60422e8d055840a4a276b5b600b981490941814b94a8959b142d206e201edf5"),
    "pushback": (["--push", "-2.0", "--push-time", "2.5"],
                 "1b6a1a5466dfd4084099b2949b392cdc8369ebf0aa4927ebc8de8930c9d07c7f", "f36f911796530ccabb2a3f6ea35a1e30820cf103c10c30886e4b5d399c58d4d0"),
    "penalty": (["--contact", "penalty"],
                "a978ba76bb662f175cf790e322853491eb60248db4e76f9a503f9ffaf2de0e09", "92d08b18ec37a4a7364b1528a95328d0bb9316964d428d4e44aedef561ceb2ff"),
    "torque_free": (["--actuation", "torque", "--torso", "free"],
                    "d4d27223f3c48839def697961e3190d456f078ec1e1fe7523f54ef0a673372b0", "e9a6085f3ddb0ef9da32c53709a2122034ca925a7ac894c06b417bc232ecf519"),
    "slope": (["--slope", "5", "--terrain-at", "0.5"],
              "679c90f3f8fff3d36745c8f6a1fd7d8655612df34d2d83e61f84a9f40943d5f9", "a1bc75b7500ff8db589229ea8b7fb5598d8c2c0eda5685740c553d10092c1ecc"),
    "rough": (["--rough", "0.01", "--terrain-at", "0.3", "--terrain-seed", "3"],
              "5688cef8ab583ec342a6def8580dd29259ea62996a5d803f2e042e3882dd74a1", "bb386282a831a6fa6a33ee1246f076ce5ead9451df026e6ad6350c746dcc4922"),
    "paper": (["--paper"], "a1380f963c05a2e82dd49ee784cd63aeed472cd15449f54a48559323276abcaa",
              "7d9b810f4ec7b0c2345363e34a2dd56344c6b7378939d5b8d47017c9dd56560d"),
    "sensors": (["--angle-noise", "0.01", "--contact-chatter", "1", "--seed", "4"],
                "335e77c4cfd4b5dd90ec990fea52d2db91c3e717e6ce739f70db036f859661fe", "1c6516fa3205cef4f2e11f88c422757870175f128b4f7fb5e9e56658ec2ed429"),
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
