#!/usr/bin/env python3
"""A TraX tracker that behaves as told, for the protocol tests of rgbdbench's TraX client.

usage: scripted_tracker.py MODE [FRAME]

It writes raw protocol lines itself (not through rgbdbench_trax), so that it can also write
what a correct server never would. It reports the initial box on every frame, with confidence
0.5 and the property score=<frame index>, except as MODE says, at frame FRAME (1-based; the
initialization frame is 1):
  ok            behave
  crash         write a line to stderr and exit with status 3
  segfault      die of SIGSEGV
  hang          sleep for an hour
  garbage       write an unterminated message
  unknown       write a message of an unknown type
  two_regions   write a state with two arguments
  quit          quit with trax.reason "giving up"
  absent        report the region "0,0,0,0" (and confidence 0.25)
  empty         report the region ""
  twice         reply twice to the frame, both lines in one write
  quit_unasked  reply, then quit with trax.reason "out of memory" (one write) without being asked
  no_hello      exit at once, before any hello (FRAME ignored)
  silent        sleep for an hour before the hello (FRAME ignored)
  hello_args    a hello with an argument (FRAME ignored)
  bad_format    a hello offering the image format "jpeg" (FRAME ignored)
  ir            a hello asking for the ir channel (FRAME ignored)
  polygon       take and report polygons only (hello), throughout
  mask          take and report masks only (hello), throughout
  v1            speak protocol version 1 (images in the initialize), throughout
  flood         write 1 MB to stderr before every reply, throughout (no deadlock may follow)
  chatter       print non-protocol lines on stdout before every reply, throughout
  record        append "<frame> <channel>:<format> ..." per request to $RECORD, throughout;
                FRAME is then the image formats to offer, e.g. "memory" (default "path;memory;buffer")
"""
import os
import signal
import sys
import time

mode = sys.argv[1]
when = int(sys.argv[2]) if len(sys.argv) > 2 and sys.argv[2].isdigit() else -1
offer = sys.argv[2] if mode == "record" and len(sys.argv) > 2 else "path;memory;buffer"
out = sys.stdout


def send(line):
    out.write(line + "\n")
    out.flush()


def quoted(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def tokens(line):
    """The quoted arguments of a line our client wrote (it quotes everything)."""
    parts, current, inside, escape = [], [], False, False
    for c in line[line.index(" ") + 1:] if " " in line else "":
        if escape:
            current.append("\n" if c == "n" else c)
            escape = False
        elif c == "\\":
            escape = True
        elif c == '"':
            if inside:
                parts.append("".join(current))
                current = []
            inside = not inside
        elif inside:
            current.append(c)
    return parts


if mode == "silent":
    sys.stderr.write("scripted_tracker: loading a very large model\n")
    sys.stderr.flush()
    time.sleep(3600)
if mode == "no_hello":
    sys.stderr.write("scripted_tracker: no hello today\n")
    sys.exit(5)
regions = {"polygon": "polygon;", "mask": "mask;"}.get(mode, "rectangle;")
version = 1 if mode == "v1" else 4
hello = ['"trax.version=%d"' % version, quoted("trax.region=" + regions),
         quoted("trax.image=" + ("jpeg;" if mode == "bad_format" else offer + ";")),
         quoted("trax.channels=" + ("color;ir;" if mode == "ir" else "color;depth;")),
         '"trax.name=scripted"']
if mode == "hello_args":
    hello.insert(0, '"unexpected"')
send("@@TRAX:hello " + " ".join(hello))

region, frame = None, 0
for line in sys.stdin:
    line = line.rstrip("\n")
    if not line.startswith("@@TRAX:"):
        continue
    name = line[7:].split(" ", 1)[0]
    args = tokens(line)
    if name == "quit":
        sys.exit(0)
    if name == "initialize" and version == 4:
        if args:
            region = args[0]
        continue
    if name == "initialize":  # version 1: images, then the region
        region = args[-1]
        args = args[:-1]
    frame += 1
    if mode == "record":
        with open(os.environ["RECORD"], "a") as record:
            kinds = ["%s:%s" % (c, "path" if a.startswith("file:") else a.split(":", 1)[0])
                     for c, a in zip(("color", "depth"), args)]
            record.write("%d %s\n" % (frame, " ".join(kinds)))
    if mode == "flood":
        sys.stderr.write(("x" * 1023 + "\n") * 1024)
        sys.stderr.flush()
    if mode == "garbage_then_last_words" and frame < when:  # its tail full before the break
        for i in range(40):
            sys.stderr.write("scripted_tracker: line %02d %s\n" % (i, "y" * 373))  # 400 bytes a line
        sys.stderr.flush()
    if mode == "chatter":
        print("loading weights... frame %d" % frame, flush=True)
    if frame == when:
        if mode == "crash":
            sys.stderr.write("scripted_tracker: crashing at frame %d\n" % frame)
            sys.stderr.flush()
            os._exit(3)
        if mode == "segfault":
            sys.stderr.write("scripted_tracker: segfault at frame %d\n" % frame)
            sys.stderr.flush()
            os.kill(os.getpid(), signal.SIGSEGV)
        if mode == "hang":
            sys.stderr.write("scripted_tracker: hanging at frame %d\n" % frame)
            sys.stderr.flush()
            time.sleep(3600)
        if mode == "garbage":
            send('@@TRAX:state "1,2,3,4')
            continue
        if mode == "garbage_then_last_words":  # a break; its last words when it is stopped
            send('@@TRAX:state "1,2,3,4')
            continue
        if mode == "unknown":
            send('@@TRAX:statusreport "1,2,3,4"')
            continue
        if mode == "two_regions":
            send('@@TRAX:state "1,2,3,4" "5,6,7,8"')
            continue
        if mode == "quit":
            send('@@TRAX:quit "trax.reason=giving up"')
            sys.exit(0)
        if mode == "twice":  # two replies to one frame, in one write
            line = "@@TRAX:state %s" % quoted(region)
            out.write(line + "\n" + line + "\n")
            out.flush()
            continue
        if mode == "quit_unasked":  # its reply, then a quit of its own
            out.write("@@TRAX:state %s\n@@TRAX:quit \"trax.reason=out of memory\"\n"
                      % quoted(region))
            out.flush()
            continue
        if mode == "absent":
            send('@@TRAX:state "0,0,0,0" "confidence=0.25"')
            continue
        if mode == "empty":
            send('@@TRAX:state ""')
            continue
    send("@@TRAX:state %s \"confidence=0.5\" \"score=%d\"" % (quoted(region), frame))

if mode == "garbage_then_last_words":  # its input closed: it is being stopped
    sys.stderr.write("scripted_tracker: last words after the break\n")
    sys.stderr.flush()
