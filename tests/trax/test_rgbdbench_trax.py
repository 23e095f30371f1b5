"""The pure-Python TraX module (python/rgbdbench_trax.py) against the protocol specification
(votchallenge/trax docs/protocol.rst) and the reference library's behaviour: messages,
escaping, properties, regions, base64 images, and the server's state machine with every way a
client can break it. Run: python3 -m unittest test_rgbdbench_trax (with python/ on the path)."""
import base64
import io
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import rgbdbench_trax as trax  # noqa: E402


class Messages(unittest.TestCase):
    def test_written_as_the_reference_library_writes_them(self):
        self.assertEqual(trax.format_message("state", ["1,2,3,4"], {"confidence": 0.5}),
                         '@@TRAX:state "1,2,3,4" "confidence=0.5"\n')
        self.assertEqual(trax.format_message("quit"), "@@TRAX:quit\n")
        with self.assertRaises(ValueError):
            trax.format_message("state", [], {"bad key": 1})

    def test_escapes_round_trip(self):
        nasty = 'a "quoted" \\path\\ with\nnewline'
        line = trax.format_message("frame", [nasty, ""], {"trax.reason": 'x\n"y"'})
        self.assertEqual(line.count("\n"), 1)
        self.assertEqual(trax.parse_message(line), ("frame", [nasty, ""], {"trax.reason": 'x\n"y"'}))

    def test_properties_need_a_valid_key_before_the_equals_sign(self):
        name, args, props = trax.parse_message(
            '@@TRAX:frame "image:2;1;gray8;AAE=" "file:///a=b.png" "k.e_y=v=w" plain')
        self.assertEqual(args, ["image:2;1;gray8;AAE=", "file:///a=b.png", "plain"])
        self.assertEqual(props, {"k.e_y": "v=w"})
        self.assertEqual(trax.parse_message('@@TRAX:state "%s=1"' % ("k" * 65))[1], ["k" * 65 + "=1"])

    def test_names_are_case_insensitive_and_status_is_state(self):
        self.assertEqual(trax.parse_message("@@TRAX:HELLO")[0], "hello")
        self.assertEqual(trax.parse_message('@@TRAX:status "1,2,3,4"')[0], "state")

    def test_lines_without_the_prefix_are_not_messages(self):
        self.assertIsNone(trax.parse_message("hello world"))
        self.assertIsNone(trax.parse_message(" @@TRAX:hello"))

    def test_malformed_messages_are_protocol_errors(self):
        for line, why in [("@@TRAX:greet", "unknown TraX message 'greet'"),
                          ('@@TRAX:state "1,2', "not closed"),
                          ('@@TRAX:state "1"x', "straight after a closing quote"),
                          ("@@TRAX:state a\\", "ends in an escape"),
                          ('@@TRAX:state"1"', "a space must follow")]:
            with self.assertRaises(trax.ProtocolError) as caught:
                trax.parse_message(line)
            self.assertIn(why, str(caught.exception))


class Regions(unittest.TestCase):
    def test_rectangle_polygon_mask_bounds(self):
        self.assertEqual(trax.parse_region("10.5,20,30,40").bounds(), (10.5, 20, 30, 40))
        self.assertEqual(trax.parse_region("50,30,60,40,50,50,40,40").bounds(), (40, 30, 20, 20))
        mask = trax.parse_region("mask:10,20,4,3,5,2,2,1")
        self.assertEqual(mask.mask, [[0, 0, 0, 0], [0, 1, 1, 0], [0, 1, 0, 0]])
        self.assertEqual(mask.bounds(), (11, 21, 2, 2))
        self.assertEqual(trax.format_region(mask), "mask:10,20,4,3,5,2,2,1")
        self.assertEqual(trax.format_region(trax.parse_region("mask:0,0,2,2,0,1")), "mask:0,0,2,2,0,1")

    def test_no_region(self):
        for text in ["", "0", "nan,nan,nan,nan", "5,5,0,0"]:
            self.assertIsNone(trax.parse_region(text).bounds(), text)
        self.assertEqual(trax.format_region(None), "0,0,0,0")

    def test_numbers_are_written_exactly(self):
        box = (0.1, 1 / 3.0, 1e-7, 12345.678901234567)
        self.assertEqual(trax.parse_region(trax.format_region(box)).bounds(), box)
        self.assertEqual(trax.format_region((1, 2, 3, 4)), "1,2,3,4")

    def test_bad_regions(self):
        for text, why in [("1,2,3", "fit no region format"), ("1,x,3,4", "not a number"),
                          ("circle:1,2,3", "unknown region type"), ("mask:0,0,2,2,5", "overflow")]:
            with self.assertRaises(trax.ProtocolError) as caught:
                trax.parse_region(text)
            self.assertIn(why, str(caught.exception))


class Images(unittest.TestCase):
    def test_base64_memory_images(self):
        image = trax.parse_image("image:2;1;gray16;" + base64.b64encode(b"\x01\x00\x02\x01").decode())
        self.assertEqual((image.kind, image.width, image.height, image.pixel_format), ("memory", 2, 1, "gray16"))
        self.assertEqual(image.data, b"\x01\x00\x02\x01")
        self.assertEqual(trax.format_image(image), "image:2;1;gray16;AQACAQ==")

    def test_paths_and_buffers(self):
        self.assertEqual(trax.parse_image("file:///a/b.png").path, "/a/b.png")
        self.assertEqual(trax.parse_image("/a/b.png").path, "/a/b.png")
        png = b"\x89PNG\r\n\x1a\n"
        self.assertEqual(trax.parse_image("data:image/png;" + base64.b64encode(png).decode()).data, png)
        self.assertEqual(trax.parse_image("data:image/png;base64," + base64.b64encode(png).decode()).data, png)

    def test_bad_images(self):
        for text, why in [("image:2;1;gray16;AAE=", "2 bytes of data, expected 4"),
                          ("image:2;1;gray12;AAAA", "unknown pixel format"),
                          ("image:1;1;rgb;AA!A", "not valid base64"),
                          ("image:1;1;rgb;AAA", "not valid base64"),
                          ("data:image/gif;AAAA", "not image/png"),
                          ("http://x/a.png", "url images")]:
            with self.assertRaises(trax.ProtocolError) as caught:
                trax.parse_image(text)
            self.assertIn(why, str(caught.exception))


def session(lines, **kwargs):
    """A Server on scripted input; returns it and its output stream."""
    output = io.StringIO()
    server = trax.Server(input=io.StringIO("".join(l + "\n" for l in lines)), output=output, **kwargs)
    return server, output


def sent(output):
    return [trax.parse_message(l) for l in output.getvalue().splitlines()]


class ServerStates(unittest.TestCase):
    images = '"file:///c.png" "file:///d.png"'

    def test_hello(self):
        _, output = session([], channels=["color", "depth"], image_formats=["path", "memory"], name="t")
        name, args, props = sent(output)[0]
        self.assertEqual((name, args), ("hello", []))
        self.assertEqual(props["trax.version"], "4")
        self.assertEqual(props["trax.channels"], "color;depth;")
        self.assertEqual(props["trax.image"], "path;memory;")
        self.assertEqual(props["trax.region"], "rectangle;")

    def test_version_4_and_legacy_initialize_and_frames(self):
        server, output = session(['@@TRAX:initialize "1,2,3,4" "k=v"', "noise",
                                  "@@TRAX:frame " + self.images,
                                  "@@TRAX:frame " + self.images,
                                  "@@TRAX:initialize " + self.images + ' "5,6,7,8"',
                                  "@@TRAX:quit"], channels=["color", "depth"])
        r = server.wait()
        self.assertEqual((r.type, r.region.bounds(), r.images["depth"].path, r.properties),
                         ("initialize", (1, 2, 3, 4), "/d.png", {"k": "v"}))
        server.status((1, 2, 3, 4), {"confidence": 1.0})
        self.assertEqual(server.wait().type, "frame")
        server.status(None)
        r = server.wait()
        self.assertEqual((r.type, r.region.bounds()), ("initialize", (5, 6, 7, 8)))
        self.assertEqual(server.wait().type, "quit")
        states = [m for m in sent(output) if m[0] == "state"]
        self.assertEqual(states, [("state", ["1,2,3,4"], {"confidence": "1.0"}), ("state", ["0,0,0,0"], {})])

    def test_every_protocol_break_quits_with_a_reason(self):
        cases = [(["@@TRAX:frame " + self.images], "frame before initialize"),
                 (["@@TRAX:hello"], "a client does not send hello"),
                 (['@@TRAX:state "1,2,3,4"'], "a client does not send state"),
                 (["@@TRAX:dance"], "unknown TraX message"),
                 (['@@TRAX:initialize "1,2,3,4" "x" "y" "z"'], "initialize with 4 arguments"),
                 (['@@TRAX:initialize "5,5,0,0"', "@@TRAX:frame " + self.images], "no area"),
                 (['@@TRAX:initialize "1,2,3,4"', '@@TRAX:frame "file:///c.png"'], "frame with 1 images"),
                 (['@@TRAX:initialize "1,2,3,4"', '@@TRAX:frame "image:1;1;rgb;AAAA" "file:///d.png"'],
                  "a memory image where the hello offered path"),
                 (['@@TRAX:initialize "1,2,3,4"', '@@TRAX:initialize "1,2,3,4"'], "a second object")]
        for lines, why in cases:
            server, output = session(lines, channels=["color", "depth"])
            with self.assertRaises(trax.ProtocolError):
                while True:
                    if server.wait().type == "quit":
                        break
            name, _, props = sent(output)[-1]
            self.assertEqual(name, "quit", lines)
            self.assertIn(why, props["trax.reason"])

    def test_end_of_input_is_a_quit_and_an_exception_in_the_tracker_is_reported(self):
        server, _ = session([])
        self.assertEqual(server.wait().type, "quit")
        output = io.StringIO()
        with self.assertRaises(ZeroDivisionError):
            with trax.Server(input=io.StringIO(""), output=output):
                1 / 0
        name, _, props = sent(output)[-1]
        self.assertEqual(name, "quit")
        self.assertIn("ZeroDivisionError", props["trax.reason"])


if __name__ == "__main__":
    unittest.main()
