# SPDX-License-Identifier: Apache-2.0
"""The walks of sim_box2d are the same bit for bit as before the outside-controller API.

    python3 sim_box2d/tests/same_log.py SIM_BOX2D [--print]

Runs the binary for each case below (8 s), hashes the streamed log CSV (every float the
sim holds, at 9 significant digits) and the summary (timings and the model's path left
out), and compares with the SHA-256s recorded from the binary of main without the API
(commit d1ea1f7, where libcpg's controller stepped Box2D directly; the same hashes as this
branch's binary). Exit 1 on any difference; --print prints the hashes instead (how they were
recorded). A change of libcpg's numerics on purpose changes the walks: then record the hashes
again from the binary of the main that has it, before the plant is touched. The walking
default level_gain 0.3 (issue 12) is such a change: every case also runs with
"--level-gain 0" against the hashes recorded from d1ea1f7 (the same bit for bit), and the
defaults' walks against LEVEL_ON, recorded with --print from the branch that made the change.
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
# the hip level calibration (issue 12) added these settings and made the walking default
# level_gain 0.3: the cases run with "--level-gain 0" against the hashes above (the plant and
# libcpg otherwise unchanged, bit for bit), and the default ones against LEVEL_ON below
ADDED_PARAMS = ("level_gain", "level_offset_max_rad")
# the swing-leg retraction and r0 0.75 of the walking defaults (issue 12) came later still:
# every run here turns them off, so the walks are the recorded ones (the plant unchanged);
# so too the foot placement that followed (it changes the walks where the hip speed passes
# place_speed, e.g. the pushes)
BEFORE_RETRACTION = ["--retract-angle", "0", "--r0", "0.7", "--place-gain", "0"]
OFF = ["--level-gain", "0"]
# settings added after both recordings, at their defaults (the same walk): left out of every hash
ADDED_LATER = ("torso_inertia_kg_m2", "boom_stiffness_Nm_per_rad", "boom_damping_Nms_per_rad",
               "hip_range_rad", "retract_angle_rad", "retract_phase_rad",
               "place_gain_rad_s_per_m", "place_speed_m_s", "place_filter_s")
# model keys added after both recordings (the default hip_range builds the bundled model's r0)
ADDED_MODEL = ("file", "hip_range_rad", "r0_built")
# case -> (log sha256, summary sha256) with the walking defaults' level_gain 0.3 (--paper: off)
LEVEL_ON = {
    "default": ("d1cfd7914f95baae98f0c7e52c8fe02ae65c91618a369098a475d9578b4bd061",
               "ee91ad1e6cdb79ef22dc232aea7b307ca8cbf78213db4988bbc5ede6f7fc4398"),
    "push": ("8d4b9fca0638cea24c372fb020305ff1c410e5516d1a4484a8f639736fab28df",
            "65eeaa9616efe9ab94828ef6daac6f0d510c91e644dac1eb5cf04b72c9f69e34"),
    "pushback": ("6bff9c27f34b48d688bd9d54d1fd03fb522e818bdcd4a9ec26b94c18101bcbb1",
                "77b2dd00fb10e696ede4abef5126210f2447d124dfa18ee8f08a0af643cac057"),
    "penalty": ("db852534d65cbc9ab152948a19fc75e56a34167285b89f5eefe5c64046d5a03d",
               "ea11ccaa79964c223cc59c8f0868c67c31a40e25f669cc0bbbb7e71bfc1d90fd"),
    "torque_free": ("cceab0ccd30dbfc9f82ab0b38ca51139d22a1de015f655b7219be6a148efffa0",
                   "37dc899bb5503141f0dbbdbae6dad7956cd57c1a10ca4003862d8b4784001b36"),
    "slope": ("4be38b5648a196cc1f8830603fff2aeb50987dd27518df24898f522fa07321b5",
             "8539837bbbdc1b96070f086f9d6c161f5e3770eeb706ede119eb45c5ef7016e1"),
    "rough": ("ceb0f813c0c7f949429607851e702c749aecf8ac9629b73d0be4753b3965e61e",
             "c399e2a85613992cbbe4856048c5cf3de70be6495c3b3bdd6fba690ef95e43a5"),
    "sensors": ("45e9a5c7c08546d2dd878843e855a6021b8e925260f7e097e99d07a727bd47eb",
               "0e96a69565aa17bba7a8d67efaf74b7b80a8f64479f76e81f783b75526956ade"),
}


def summary_hash(path, strip_added=True):
    s = json.load(open(path))
    for k in TIMING + ADDED:
        s.pop(k, None)
    for k in ADDED_MODEL:
        s.get("model", {}).pop(k, None)
    for k in ADDED_LATER:
        s.get("params", {}).pop(k, None)
    if strip_added:
        for k in ADDED_PARAMS:
            s.get("params", {}).pop(k, None)
    return hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()


def walk(binary, tmp, name, opts, strip_added):
    log = os.path.join(tmp, name + ".csv")
    summ = os.path.join(tmp, name + ".json")
    subprocess.run([binary, "--duration", "8", "--quiet", "--log", log, "--summary", summ] + opts,
                   check=True, stdout=subprocess.DEVNULL)
    return hashlib.sha256(open(log, "rb").read()).hexdigest(), summary_hash(summ, strip_added)


def main(binary, show):
    bad = 0
    n = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, (opts, log_ref, sum_ref) in CASES.items():
            if name != "paper":  # --paper has these off already (and refuses no option)
                opts = opts + BEFORE_RETRACTION
            runs = [("off", opts + OFF, (log_ref, sum_ref), True)]
            if name != "paper":  # --paper has the calibration off already
                runs.append(("on", opts, LEVEL_ON.get(name), False))
            for tag, o, ref, strip in runs:
                got = walk(binary, tmp, name, o, strip)
                if show:
                    print('"%s" (level %s): log %s summary %s' % (name, tag, got[0], got[1]))
                    continue
                ok = ref is not None and got == tuple(ref)
                n += 1
                bad += not ok
                print("same_log: %-12s level %-3s %s" % (name, tag, "same" if ok else
                                                        "DIFFERS: log %s summary %s" % got))
    if not show:
        print("same_log: %d of %d walks differ" % (bad, n))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], "--print" in sys.argv[2:]))
