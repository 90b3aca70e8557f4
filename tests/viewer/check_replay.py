#!/usr/bin/env python3
"""Checks a replay page (htamp-view / htamp-plan --html) in headless Chromium against its plan file.

  check_replay.py CHECK --html PAGE --plan PLAN.json [--chromium chromium] [--work DIR] [--break-page]

CHECK is one of
  pick_palm     at the first pick's grasp configuration (the last of its approach): no script error,
                and the palm pose the page's forward kinematics computes equals the plan's hand_pose
                within 1 mm and 1 mrad;
  final_blocks  at the plan's last configuration: no script error, and every block the page shows is
                where the plan's final_state puts it, within 1 mm;
  screenshot    top-down screenshots (the page's camera=top) with and without the robot, at the first
                pick and at the end: the pixels that differ (the robot) lie around the plan's stance
                there (within 0.25 m), and there are enough of them;
  frame_time    prints the page's median frame time over --frames frames spread evenly over the whole
                plan (default 300), and fails when it is --max-ms or more (default 33).
--break-page checks a copy of the page with a script error injected (the test of the test: it must fail).
Exit status 0 when the check holds, 1 when it does not, 2 on a usage or environment error.
"""
import argparse, html, json, math, os, pathlib, re, shutil, struct, subprocess, sys, tempfile, zlib

FLAGS = ["--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-gpu-sandbox", "--hide-scrollbars", "--mute-audio", "--no-first-run"]
WIDTH, HEIGHT = 1000, 700


class Failed(Exception):
    pass


def chromium(args, browser, work, timeout=180):
    profile = tempfile.mkdtemp(prefix="chromium-", dir=work)
    try:
        r = subprocess.run([browser] + FLAGS + [f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}"] + args,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise Failed(f"chromium did not finish within {timeout} s: {' '.join(args)}")
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    return r.stdout.decode("utf-8", "replace")


def page_state(page, fragment, browser, work):
    url = pathlib.Path(page).resolve().as_uri() + "#" + fragment
    dom = chromium(["--dump-dom", url], browser, work)
    m = re.search(r'<pre id="htamp-state"[^>]*>(.*?)</pre>', dom, re.S)
    if not m:
        raise Failed(f"no #htamp-state in the dumped DOM of {url} ({len(dom)} characters)")
    state = json.loads(html.unescape(m.group(1)))
    print(f"state at #{fragment}: " + json.dumps({k: state.get(k) for k in (
        "action", "config", "action_name", "palm_pose", "base_pose", "frame_ms_median", "errors")}))
    if state.get("errors"):
        raise Failed(f"the page recorded script errors at #{fragment}: {state['errors']}")
    if not state.get("ready"):
        raise Failed(f"the page did not finish (no 'ready' in its state) at #{fragment}: {state}")
    return state


def read_png(path):
    """RGB(A) 8-bit non-interlaced PNG -> (width, height, channels, rows of bytes)."""
    data = pathlib.Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failed(f"{path} is not a PNG")
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise Failed(f"{path}: unsupported PNG (depth {depth}, colour type {ctype}, interlace {interlace})")
            ch = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw, stride, rows, prev = zlib.decompress(idat), w * ch, [], bytearray(w * ch)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], prev[i - ch] if i >= ch else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows


def first_pick(plan):
    for i, a in enumerate(plan["actions"]):
        if a["type"] == "pick":
            return i, a
    raise Failed("the plan has no pick")


def quat_angle(a, b):
    d = abs(sum(x * y for x, y in zip(a, b))) / (math.sqrt(sum(x * x for x in a)) * math.sqrt(sum(y * y for y in b)))
    return 2 * math.acos(min(1.0, d))


def check_pick_palm(page, plan, browser, work):
    i, pick = first_pick(plan)
    k = len(pick["approach"]) - 1
    s = page_state(page, f"action={i}&config={k}&panel=0", browser, work)
    if s["action"] != i or s["config"] != k:
        raise Failed(f"the page shows action {s['action']} configuration {s['config']}, not {i}, {k}")
    got, want = s["palm_pose"], pick["hand_pose"]
    dp = math.dist(got[:3], want[:3])
    da = quat_angle(got[3:], want[3:])
    print(f"pick actions[{i}] ({pick['object']}), configuration {k}: page palm {got}, plan hand_pose {want}: "
          f"{dp * 1000:.4f} mm, {da * 1000:.4f} mrad apart")
    if dp > 1e-3 or da > 1e-3:
        raise Failed(f"the page's palm is {dp * 1000:.3f} mm / {da * 1000:.3f} mrad from the plan's hand_pose")


def check_final_blocks(page, plan, browser, work):
    last = len(plan["actions"]) - 1
    s = page_state(page, f"action={last}&config=1000000&panel=0", browser, work)
    if s["frame"] != s["frames"] - 1:
        raise Failed(f"the page is at frame {s['frame']} of {s['frames']}, not the last")
    final = plan["final_state"]["objects"]
    if sorted(final) != sorted(s["blocks"]):
        raise Failed(f"the page shows blocks {sorted(s['blocks'])}, the plan's final state has {sorted(final)}")
    worst = 0.0
    for name, o in sorted(final.items()):
        d = math.dist(s["blocks"][name], o["pose"][:3])
        worst = max(worst, d)
        print(f"  {name}: page {s['blocks'][name]}, plan {o['pose'][:3]} on {o['on']}: {d * 1000:.4f} mm")
        if d > 1e-3:
            raise Failed(f"block {name} is shown {d * 1000:.3f} mm from where the plan's final state puts it")
    print(f"all {len(final)} blocks within {worst * 1000:.4f} mm of the final state")


def robot_pixels(page, fragment, scenario_room, browser, work, tag):
    files = {}
    for shown in ("1", "0"):
        out = os.path.join(work, f"{tag}-robot{shown}.png")
        url = pathlib.Path(page).resolve().as_uri() + f"#{fragment}&camera=top&panel=0&follow=0&robot={shown}"
        chromium([f"--screenshot={out}", url], browser, work)
        if not os.path.exists(out):
            raise Failed(f"chromium wrote no screenshot for {url}")
        files[shown] = read_png(out)
    (w, h, ch, a), (_, _, ch2, b) = files["1"], files["0"]
    xs, ys = [], []
    for y in range(h):
        ra, rb = a[y], b[y]
        for x in range(w):
            if sum(abs(ra[x * ch + c] - rb[x * ch2 + c]) for c in range(3)) > 30:
                xs.append(x)
                ys.append(y)
    # The page's top view: the room's centre in the middle, the room with 5% margin each side,
    # +x to the right, +y up (docs/viewer.md).
    (x0, y0), (x1, y1) = scenario_room
    s = min(w / ((x1 - x0) * 1.1), h / ((y1 - y0) * 1.1))
    to_world = lambda px, py: ((x0 + x1) / 2 + (px + 0.5 - w / 2) / s, (y0 + y1) / 2 - (py + 0.5 - h / 2) / s)
    return len(xs), (to_world(sum(xs) / len(xs), sum(ys) / len(ys)) if xs else None), s


def check_screenshot(page, plan, scenario, browser, work):
    room = (scenario["room"]["min"], scenario["room"]["max"])
    i, pick = first_pick(plan)
    last = len(plan["actions"]) - 1
    for tag, fragment, where in (("pick", f"action={i}&config={len(pick['approach']) - 1}", pick["stance"]),
                                 ("end", f"action={last}&config=1000000", plan["final_state"]["robot"])):
        n, centre, scale = robot_pixels(page, fragment, room, browser, work, tag)
        # The robot seen from above covers about 0.5 m x 0.3 m; ask for a third of that.
        need = int(0.05 * scale * scale)
        if n < need or centre is None:
            raise Failed(f"{tag}: only {n} pixels change when the robot is hidden (need {need}): no robot drawn")
        d = math.dist(centre, where[:2])
        print(f"{tag} (#{fragment}): {n} robot pixels centred at ({centre[0]:.3f}, {centre[1]:.3f}); the plan's "
              f"stance ({where[0]:.3f}, {where[1]:.3f}): {d:.3f} m apart")
        if d > 0.25:
            raise Failed(f"{tag}: the robot is drawn {d:.3f} m from where the plan says it stands")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("check", choices=["pick_palm", "final_blocks", "screenshot", "frame_time"])
    ap.add_argument("--html", required=True)
    ap.add_argument("--plan", required=True)
    ap.add_argument("--scenario")
    ap.add_argument("--chromium", default="chromium")
    ap.add_argument("--work", default=None)
    ap.add_argument("--break-page", action="store_true")
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--max-ms", type=float, default=33.0)
    a = ap.parse_args()
    browser = shutil.which(a.chromium)
    if not browser:
        print(f"check_replay: no browser '{a.chromium}' (tests/viewer/install-chromium installs it)", file=sys.stderr)
        return 2
    work = a.work or tempfile.mkdtemp(prefix="htamp-viewer-")
    os.makedirs(work, exist_ok=True)
    page = a.html
    if a.break_page:
        text = pathlib.Path(page).read_text()
        marker = '<script id="htamp-main">\n'
        if marker not in text:
            print("check_replay: the page has no main script to break", file=sys.stderr)
            return 2
        page = os.path.join(work, "broken.html")
        pathlib.Path(page).write_text(text.replace(marker, marker + "htampNoSuchFunction();\n", 1))
        print(f"checking a broken copy of the page: {page}")
    plan = json.loads(pathlib.Path(a.plan).read_text())
    try:
        if a.check == "pick_palm":
            check_pick_palm(page, plan, browser, work)
        elif a.check == "final_blocks":
            check_final_blocks(page, plan, browser, work)
        elif a.check == "screenshot":
            if not a.scenario:
                ap.error("screenshot needs --scenario")
            check_screenshot(page, plan, json.loads(pathlib.Path(a.scenario).read_text()), browser, work)
        else:
            s = page_state(page, f"action=0&config=0&panel=0&bench={a.frames}", browser, work)
            print(f"median frame time {s['frame_ms_median']} ms over {s['frame_ms_frames']} of {s['frames']} frames "
                  f"(kinematics {s['frame_ms_kinematics']} ms, render {s['frame_ms_render']} ms), "
                  f"window {WIDTH}x{HEIGHT}")
            if s["frame_ms_median"] is None or s["frame_ms_median"] >= a.max_ms:
                raise Failed(f"the median frame time {s['frame_ms_median']} ms is not under {a.max_ms} ms")
    except Failed as e:
        print(f"FAILED: {e}")
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
