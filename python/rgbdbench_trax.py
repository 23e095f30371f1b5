"""TraX for trackers written in Python, with nothing but the standard library.

A tracker process that speaks the VOT toolkit's TraX protocol (votchallenge/trax,
docs/protocol.rst) on its standard input and output can be run by rgbdbench (the "trax" plugin)
and by the VOT toolkit alike. This module is the tracker's side of that conversation::

    import rgbdbench_trax as trax

    with trax.Server(channels=["color", "depth"], image_formats=["path", "memory"]) as server:
        while True:
            request = server.wait()
            if request.type == "quit":
                break
            color = request.images["color"]        # a PathImage, MemoryImage or BufferImage
            if request.type == "initialize":
                box = request.region.bounds()      # (x, y, w, h)
                ...                                # start tracking
            else:
                ...                                # track
            server.status(box, {"confidence": 0.9})   # None for "target absent"

Messages are lines "@@TRAX:<name> <arguments>", each argument quoted with double quotes and
escaped with backslashes (\\" \\\\ \\n), named arguments written "key=value". Protocol version 4
is spoken (an initialize carries the region and the frame that follows it the images); clients
of versions 1 to 3 (images in the initialize) are understood too. Anything that breaks the
protocol raises ProtocolError after telling the client why with a quit message.

While a Server is open, print() goes to standard error: standard output carries the protocol.
"""

import base64
import io
import math
import os
import re
import sys

__all__ = [
    "PREFIX", "VERSION", "ProtocolError", "Region", "PathImage", "MemoryImage", "BufferImage",
    "Request", "Server", "format_message", "parse_message", "parse_region", "format_region",
    "parse_image", "format_image",
]

PREFIX = "@@TRAX:"
VERSION = 4
MESSAGES = ("hello", "initialize", "frame", "state", "quit")
_KEY = re.compile(r"^[A-Za-z0-9._]{1,64}$")


class ProtocolError(Exception):
    """The other side broke the TraX protocol (or sent what cannot be decoded)."""


# ---------------------------------------------------------------------------------------------
# Messages

def _quote(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def format_message(name, arguments=(), properties=None):
    """The message as one line, newline included: arguments, then key=value properties."""
    if name not in MESSAGES:
        raise ValueError("unknown TraX message %r" % name)
    parts = [PREFIX + name]
    parts += [_quote(str(argument)) for argument in arguments]
    for key, value in (properties or {}).items():
        if not _KEY.match(key):
            raise ValueError("%r is not a valid TraX property key" % key)
        parts.append(_quote("%s=%s" % (key, _property_text(value))))
    return " ".join(parts) + "\n"


def _property_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same float
    return str(value)


def parse_message(line):
    """(name, arguments, properties) of a message line, or None for a line without the prefix.

    Raises ProtocolError for a line that starts with the prefix but is malformed. Names are
    case-insensitive and "status" is read as "state", as the reference library does.
    """
    line = line.rstrip("\n")
    if not line.startswith(PREFIX):
        return None
    if line.endswith("\r"):
        line = line[:-1]
    i = len(PREFIX)
    j = i
    while j < len(line) and line[j].isalnum():
        j += 1
    name = line[i:j].lower()
    if j < len(line) and line[j] != " ":
        raise ProtocolError("malformed TraX message (a space must follow the name %r)" % name)
    if name == "status":
        name = "state"
    if name not in MESSAGES:
        raise ProtocolError("unknown TraX message %r (known: %s)" % (name, ", ".join(MESSAGES)))
    arguments, properties = [], {}
    i = j
    while i < len(line):
        if line[i] in " \r":
            i += 1
            continue
        token = []
        if line[i] == '"':
            i += 1
            closed = False
            while i < len(line):
                # The run up to the next quote or escape at once: images are megabytes.
                quote, escape = line.find('"', i), line.find("\\", i)
                if quote < 0 and escape < 0:
                    break
                stop = quote if escape < 0 or 0 <= quote < escape else escape
                token.append(line[i:stop])
                i = stop + 1
                if stop == quote:
                    closed = True
                    break
                if i >= len(line):
                    break
                token.append("\n" if line[i] == "n" else line[i])
                i += 1
            if not closed:
                raise ProtocolError("malformed TraX %s message: a quoted argument is not closed" % name)
            if i < len(line) and line[i] != " ":
                raise ProtocolError("malformed TraX %s message: text straight after a closing quote" % name)
        else:
            while i < len(line) and line[i] != " ":
                space, escape = line.find(" ", i), line.find("\\", i)
                space = len(line) if space < 0 else space
                stop = space if escape < 0 or space < escape else escape
                token.append(line[i:stop])
                i = stop
                if i >= len(line) or line[i] == " ":
                    break
                i += 1
                if i >= len(line):
                    raise ProtocolError("malformed TraX %s message: it ends in an escape character" % name)
                token.append("\n" if line[i] == "n" else line[i])
                i += 1
        token = "".join(token)
        key, equals, value = token.partition("=")
        if equals and _KEY.match(key):
            properties[key] = value
        else:
            arguments.append(token)
    return name, arguments, properties


# ---------------------------------------------------------------------------------------------
# Regions

class Region(object):
    """A TraX region: kind is "rectangle" (values x, y, w, h), "polygon" (x1, y1, x2, y2, ...),
    "mask" (mask_box x, y, w, h and mask, a list of rows of 0/1), "special" (a code) or "empty"."""

    def __init__(self, kind, values=(), special=0, mask_box=(0, 0, 0, 0), mask=None):
        self.kind = kind
        self.values = [float(v) for v in values]
        self.special = special
        self.mask_box = tuple(mask_box)
        self.mask = mask or []

    @staticmethod
    def rectangle(x, y, w, h):
        return Region("rectangle", (x, y, w, h))

    def bounds(self):
        """(x, y, w, h) of the axis-aligned bounds, or None (no region, or no area)."""
        if self.kind == "rectangle":
            x, y, w, h = self.values
        elif self.kind == "polygon":
            xs, ys = self.values[0::2], self.values[1::2]
            x, y, w, h = min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys)
        elif self.kind == "mask":
            rows = [r for r, row in enumerate(self.mask) if any(row)]
            cols = [c for row in self.mask for c, v in enumerate(row) if v]
            if not rows:
                return None
            x = self.mask_box[0] + min(cols)
            y = self.mask_box[1] + rows[0]
            w, h = max(cols) - min(cols) + 1, rows[-1] - rows[0] + 1
        else:
            return None
        if not (w > 0 and h > 0) or not all(math.isfinite(v) for v in (x, y, w, h)):
            return None
        return (x, y, w, h)

    def __repr__(self):
        return "Region(%s)" % format_region(self)


def _number_text(value):
    value = float(value)
    if math.isfinite(value) and value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return repr(value)  # shortest exact text; "nan" reads as no region


def _number(token, text):
    token = token.strip()
    if token.lower() in ("nan", "+nan", "-nan"):
        return float("nan")
    try:
        if not re.match(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^[+-]?inf(inity)?$", token, re.I):
            raise ValueError(token)
        return float(token)
    except ValueError:
        raise ProtocolError("region %r: %r is not a number" % (text[:80], token))


def parse_region(text):
    """The Region a region argument describes. Raises ProtocolError for text that is none."""
    if text == "":
        return Region("empty")
    body, kind = text, None
    scheme, colon, rest = text.partition(":")
    if colon:
        kinds = {"rect": "rectangle", "rectangle": "rectangle", "poly": "polygon",
                 "polygon": "polygon", "mask": "mask", "special": "special"}
        if scheme not in kinds:
            raise ProtocolError("region %r: unknown region type %r" % (text[:80], scheme))
        kind, body = kinds[scheme], rest
    numbers = [_number(t, text) for t in body.split(",")]
    if any(math.isnan(v) for v in numbers):
        return Region("special")
    n = len(numbers)
    if kind is None:
        if n == 1:
            kind = "special"
        elif n == 4:
            kind = "rectangle"
        elif n >= 6 and n % 2 == 0:
            kind = "polygon"
        else:
            raise ProtocolError("region %r: %d numbers fit no region format" % (text[:80], n))
    if kind == "special":
        if n != 1 or numbers[0] != int(numbers[0]):
            raise ProtocolError("region %r: a special region is one whole number" % text[:80])
        return Region("special", special=int(numbers[0]))
    if kind == "rectangle":
        if n != 4:
            raise ProtocolError("region %r: a rectangle is 4 numbers" % text[:80])
        return Region("rectangle", numbers)
    if kind == "polygon":
        if n < 6 or n % 2:
            raise ProtocolError("region %r: a polygon is an even count of at least 6 numbers" % text[:80])
        return Region("polygon", numbers)
    if n < 4 or any(v != int(v) for v in numbers):
        raise ProtocolError("region %r: a mask is whole numbers x,y,w,h,runs..." % text[:80])
    x, y, w, h = (int(v) for v in numbers[:4])
    if w < 0 or h < 0:
        raise ProtocolError("region %r: negative mask size" % text[:80])
    flat, value = [], 0
    for run in numbers[4:]:
        if run < 0 or len(flat) + run > w * h:
            raise ProtocolError("region %r: the run lengths overflow the mask" % text[:80])
        flat += [value] * int(run)
        value = 1 - value
    flat += [0] * (w * h - len(flat))
    return Region("mask", mask_box=(x, y, w, h), mask=[flat[r * w:(r + 1) * w] for r in range(h)])


def format_region(region):
    """The text of a Region, of (x, y, w, h), or of None (an empty rectangle: no target)."""
    if region is None:
        region = Region.rectangle(0, 0, 0, 0)
    elif not isinstance(region, Region):
        region = Region.rectangle(*region)
    if region.kind == "empty":
        return ""
    if region.kind == "special":
        return str(region.special)
    if region.kind in ("rectangle", "polygon"):
        return ",".join(_number_text(v) for v in region.values)
    runs, value, count = [], 0, 0
    for pixel in (p for row in region.mask for p in row):
        if bool(pixel) == bool(value):
            count += 1
        else:
            runs.append(count)
            count, value = 1, 1 - value
    if value:
        runs.append(count)
    return "mask:" + ",".join(str(v) for v in list(region.mask_box) + runs)


# ---------------------------------------------------------------------------------------------
# Images

class PathImage(object):
    """An image file on disk (format "path")."""
    kind = "path"

    def __init__(self, path):
        self.path = path


class MemoryImage(object):
    """Raw pixels (format "memory"): pixel_format "rgb" (R,G,B bytes), "gray8" or "gray16"
    (little-endian), rows top to bottom in data (bytes)."""
    kind = "memory"
    _BYTES = {"rgb": 3, "gray8": 1, "gray16": 2}

    def __init__(self, width, height, pixel_format, data):
        if pixel_format not in self._BYTES:
            raise ProtocolError("memory image: unknown pixel format %r (rgb, gray8, gray16)" % pixel_format)
        if width < 1 or height < 1:
            raise ProtocolError("memory image: size %dx%d out of range" % (width, height))
        expected = width * height * self._BYTES[pixel_format]
        if len(data) != expected:
            raise ProtocolError("memory image %dx%d %s: %d bytes of data, expected %d"
                                % (width, height, pixel_format, len(data), expected))
        self.width, self.height, self.pixel_format, self.data = width, height, pixel_format, data

    def array(self):
        """The pixels as a numpy array (height x width x 3 uint8, or height x width uint8 /
        uint16); needs numpy."""
        import numpy
        if self.pixel_format == "rgb":
            return numpy.frombuffer(self.data, numpy.uint8).reshape(self.height, self.width, 3)
        dtype = numpy.uint8 if self.pixel_format == "gray8" else numpy.dtype("<u2")
        return numpy.frombuffer(self.data, dtype).reshape(self.height, self.width)


class BufferImage(object):
    """An encoded image file in memory (format "buffer"): mime "image/png" or "image/jpeg"."""
    kind = "buffer"

    def __init__(self, mime, data):
        if mime not in ("image/png", "image/jpeg"):
            raise ProtocolError("buffer image: type %r is not image/png or image/jpeg" % mime)
        self.mime, self.data = mime, data


def _base64(text, what):
    try:
        if len(text) % 4:
            raise ValueError("length")
        return base64.b64decode(text, validate=True)
    except (ValueError, base64.binascii.Error):
        raise ProtocolError("%s: the data is not valid base64" % what)


def parse_image(text):
    """The image an image argument describes (path, memory or buffer)."""
    match = re.match(r"^([a-z+.\-]{1,16}):", text)
    scheme = match.group(1) if match else ""
    if scheme in ("", "file"):
        path = text[7:] if text.startswith("file://") else text[5:] if scheme else text
        if not path:
            raise ProtocolError("an empty image path")
        return PathImage(path)
    if scheme == "image":
        parts = text[6:].split(";", 3)
        if len(parts) != 4:
            raise ProtocolError("memory image %r is not image:<width>;<height>;<format>;<data>" % text[:60])
        try:
            width, height = int(parts[0]), int(parts[1])
        except ValueError:
            raise ProtocolError("memory image %r: width and height must be integers" % text[:60])
        return MemoryImage(width, height, parts[2], _base64(parts[3], "memory image"))
    if scheme == "data":
        mime, semicolon, data = text[5:].partition(";")
        if not semicolon:
            raise ProtocolError("buffer image %r is not data:<type>;<data>" % text[:60])
        for marker in ("base64,", "base64;"):
            if data.startswith(marker):
                data = data[len(marker):]
        return BufferImage(mime, _base64(data, "buffer image"))
    raise ProtocolError("url images (%r) are not supported" % text[:60])


def format_image(image):
    """The argument text of an image (the client's side; for tests and tools)."""
    if image.kind == "path":
        return "file://" + os.path.abspath(image.path)
    if image.kind == "memory":
        return "image:%d;%d;%s;%s" % (image.width, image.height, image.pixel_format,
                                      base64.b64encode(image.data).decode("ascii"))
    return "data:%s;%s" % (image.mime, base64.b64encode(image.data).decode("ascii"))


# ---------------------------------------------------------------------------------------------
# The server

class Request(object):
    """What the client asked: type "initialize" (images and region), "frame" (images) or "quit";
    images maps each channel ("color", "depth") to its image; properties are the message's
    named arguments."""

    def __init__(self, type, images=None, region=None, properties=None):
        self.type, self.images, self.region = type, images or {}, region
        self.properties = properties or {}


class Server(object):
    """The tracker's side of one TraX session on the given streams (default: this process's
    standard input and output). Sends the hello at once."""

    def __init__(self, region_formats=("rectangle",), image_formats=("path",), channels=("color",),
                 name="", identifier="", input=None, output=None, redirect_stdout=True):
        for f in region_formats:
            if f not in ("rectangle", "polygon", "mask"):
                raise ValueError("unknown region format %r" % f)
        for f in image_formats:
            if f not in ("path", "memory", "buffer"):
                raise ValueError("unknown image format %r" % f)
        for c in channels:
            if c not in ("color", "depth", "ir"):
                raise ValueError("unknown channel %r" % c)
        self.channels = list(channels)
        self.image_formats = list(image_formats)
        self._input = input if input is not None else io.TextIOWrapper(
            sys.stdin.buffer, encoding="utf-8", errors="replace", newline="\n")
        self._output = output if output is not None else sys.stdout
        self._saved_stdout = None
        if redirect_stdout and output is None:
            self._saved_stdout = sys.stdout
            sys.stdout = sys.stderr  # print() must not break into the protocol
        self._pending = None   # the region of a version-4 initialize, until its frame comes
        self._initialized = False
        self._open = True
        hello = {"trax.version": VERSION, "trax.region": ";".join(region_formats) + ";",
                 "trax.image": ";".join(image_formats) + ";",
                 "trax.channels": ";".join(channels) + ";"}
        if name:
            hello["trax.name"] = name
        if identifier:
            hello["trax.identifier"] = identifier
        self._send("hello", (), hello)

    def _send(self, name, arguments=(), properties=None):
        self._output.write(format_message(name, arguments, properties))
        self._output.flush()

    def _fail(self, message):
        self.quit("protocol error: " + message)
        raise ProtocolError(message)

    def _images(self, arguments, what):
        if len(arguments) != len(self.channels):
            self._fail("%s with %d images; the hello asked for %d (%s)"
                       % (what, len(arguments), len(self.channels), ";".join(self.channels)))
        images = {}
        for channel, text in zip(self.channels, arguments):
            try:
                image = parse_image(text)
            except ProtocolError as e:
                self._fail(str(e))
            if image.kind not in self.image_formats:
                self._fail("a %s image where the hello offered %s" % (image.kind, ";".join(self.image_formats)))
            images[channel] = image
        return images

    def _region(self, text):
        try:
            region = parse_region(text)
        except ProtocolError as e:
            self._fail(str(e))
        if region.bounds() is None:
            self._fail("initialize with region %r, which has no area" % text)
        return region

    def wait(self):
        """The client's next request. Lines without the prefix are skipped. At the end of the
        input a "quit" request is returned."""
        while True:
            line = self._input.readline()
            if line == "":
                self._open = False
                return Request("quit")
            try:
                message = parse_message(line)
            except ProtocolError as e:
                self._fail(str(e))
            if message is None:
                continue
            name, arguments, properties = message
            if name == "quit":
                self._open = False
                return Request("quit", properties=properties)
            if name == "initialize":
                if not arguments:          # version 4: forget the objects so far
                    self._pending = None
                    continue
                if len(arguments) == 1:    # version 4: the region; the images follow
                    if self._pending is not None:
                        self._fail("a second object in one initialization (one object only)")
                    self._pending = (self._region(arguments[0]), properties)
                    continue
                if len(arguments) == len(self.channels) + 1:   # versions 1-3
                    images = self._images(arguments[:-1], "initialize")
                    self._initialized = True
                    return Request("initialize", images, self._region(arguments[-1]), properties)
                self._fail("initialize with %d arguments" % len(arguments))
            if name == "frame":
                images = self._images(arguments, "frame")
                if self._pending is not None:
                    region, init_properties = self._pending
                    self._pending = None
                    self._initialized = True
                    init_properties = dict(init_properties, **properties)
                    return Request("initialize", images, region, init_properties)
                if not self._initialized:
                    self._fail("frame before initialize")
                return Request("frame", images, None, properties)
            self._fail("a client does not send %s messages" % name)

    def status(self, region, properties=None):
        """Reports the state: region is a Region, (x, y, w, h) or None (target absent);
        properties e.g. {"confidence": 0.8} (numbers become diagnostics in rgbdbench)."""
        self._send("state", [format_region(region)], properties)

    def quit(self, reason=None):
        """Ends the session, telling the client why (if it is still listening)."""
        if self._open:
            self._open = False
            try:
                self._send("quit", (), {"trax.reason": reason} if reason else None)
            except (OSError, ValueError):
                pass
        if self._saved_stdout is not None:
            sys.stdout = self._saved_stdout
            self._saved_stdout = None

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if value is not None and not isinstance(value, ProtocolError):
            self.quit("%s: %s" % (kind.__name__, value))
        else:
            self.quit()
        return False
