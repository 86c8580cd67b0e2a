"""RL-Glue 3 bytes <-> Python values, without any I/O (PROTOCOL.md §3).

Everything is big-endian: frame = int32 code, uint32 payload length, payload. An abstract type
(observation/action) is three uint32 counts, then int32s, float64s and one byte per char. A string
is a uint32 byte length and its bytes (UTF-8 here; the C codec sends strlen bytes).

Every count and length read from the wire is checked against the bytes actually present and
against the limits below before anything is allocated for it.
"""

import array
import os
import struct
import sys

try:
    import numpy
except ImportError:
    numpy = None

# The reference core exits on more than a million ints, doubles or chars in one abstract type
# (rlCopyBufferToADT, PROTOCOL.md §8); exactly 1,000,000 is allowed. We refuse the same.
MAX_COUNT = 1_000_000
# The reference has no frame limit: one bad header would make it allocate gigabytes. 64 MiB is
# far above the largest legal frame a test sends (a million doubles is 8 MB).
MAX_FRAME_BYTES = 64 << 20

STRING_ENCODING, STRING_ERRORS = "utf-8", "surrogateescape"  # arbitrary bytes survive a round trip
CHAR_ENCODING = "latin-1"  # one char <-> one byte, as Java's (b & 0xFF) and C's char

HEADER = struct.Struct(">iI")
_COUNTS = struct.Struct(">III")
_INT = struct.Struct(">i")
_UINT = struct.Struct(">I")
_DOUBLE = struct.Struct(">d")
_TERMINAL_REWARD = struct.Struct(">id")


# array's tolist() decodes big arrays about twice as fast as struct.unpack (2.5 vs 4.3 ms for
# 50,000 ints + 50,000 doubles); usable where its 'i' and 'd' items are 4 and 8 bytes.
_ARRAY_DECODE = array.array("i").itemsize == 4 and array.array("d").itemsize == 8
_SWAP = sys.byteorder == "little"
if numpy is not None:
    _NUMPY_INT, _NUMPY_DOUBLE = numpy.dtype(">i4"), numpy.dtype(">f8")


class ProtocolError(Exception):
    """Bytes that break the RL-Glue 3 protocol; the session cannot continue."""


def numpy_enabled():
    """Received non-empty int/double arrays become numpy arrays when numpy imports, as in the
    reference codec; RLGLUE_NUMPY=0 keeps plain lists even then."""
    return numpy is not None and os.environ.get("RLGLUE_NUMPY", "1") != "0"


def parse_header(header, peer="the core"):
    """(code, payload length) of an 8-byte header; refuses a length over MAX_FRAME_BYTES before
    the payload is read."""
    code, length = HEADER.unpack(header)
    if length > MAX_FRAME_BYTES:
        raise ProtocolError(f"{peer} sent code {code} announcing {length} payload bytes, over the "
                            f"{MAX_FRAME_BYTES}-byte limit; refusing to read it")
    return code, length


def frame(code, payload=b""):
    if len(payload) > MAX_FRAME_BYTES:
        raise ProtocolError(f"refusing to send code {code}: payload of {len(payload)} bytes "
                            f"exceeds {MAX_FRAME_BYTES}")
    return HEADER.pack(code, len(payload)) + payload


_MISSING = object()  # an attribute the value does not have (None is an empty array)
_EMPTY_ABSTRACT_TYPE = bytes(12)


def _pack_numbers(kind, numpy_type, values, convert, what):
    if numpy is not None and isinstance(values, numpy.ndarray):
        return values.astype(numpy_type, copy=False).tobytes()
    try:
        return struct.pack(f">{len(values)}{kind}", *values)
    except struct.error:
        pass  # e.g. floats in intArray: truncated like the reference's int()
    try:
        return struct.pack(f">{len(values)}{kind}", *map(convert, values))
    except (struct.error, TypeError, ValueError) as err:
        raise ValueError(f"{what} {list(values)[:8]}...: cannot be sent as "
                         f"{'int32' if kind == 'i' else 'float64'} values ({err})") from None


def encode_chars(chars):
    """charArray -> bytes: a str, bytes, or a sequence of 1-char str / 1-byte bytes / ints."""
    if isinstance(chars, str):
        try:
            return chars.encode(CHAR_ENCODING)
        except UnicodeEncodeError:
            raise ValueError(f"charArray {chars[:16]!r}: each char must be one byte "
                             f"(latin-1); send text as a message string instead") from None
    if isinstance(chars, (bytes, bytearray)):
        return bytes(chars)
    out = bytearray()
    for char in chars:
        if isinstance(char, (bytes, bytearray)) or (numpy is not None
                                                    and isinstance(char, numpy.bytes_)):
            if len(char) != 1:
                raise ValueError(f"charArray element {char!r} is not exactly one byte")
            out += char
        elif isinstance(char, str):
            if len(char) != 1 or ord(char) > 255:
                raise ValueError(f"charArray element {char!r} is not exactly one latin-1 "
                                 f"character (a default-filled charArray holds '' and must be "
                                 f"set before sending)")
            out.append(ord(char))
        else:
            out.append(int(char))
    return bytes(out)


def encode_string(text):
    """None -> empty; str -> UTF-8 (byte length, as C's strlen); bytes as is; else str(value)."""
    if text is None:
        data = b""
    elif isinstance(text, (bytes, bytearray)):
        data = bytes(text)
    else:
        data = str(text).encode(STRING_ENCODING, STRING_ERRORS)
    return _UINT.pack(len(data)) + data


class Writer:
    """Builds one payload."""

    def __init__(self):
        self.data = bytearray()

    def put_int(self, value):
        self.data += _INT.pack(int(value))

    def put_uint(self, value):
        value = int(value)
        if not 0 <= value < 2 ** 32:
            raise ValueError(f"{value} is not an unsigned 32-bit count (0 .. 4294967295)")
        self.data += _UINT.pack(value)

    def put_double(self, value):
        self.data += _DOUBLE.pack(float(value))

    def put_string(self, text):
        self.data += encode_string(text)

    def put_abstract_type(self, value):
        """An observation or action; None is sent empty, as the C codec sends a NULL pointer."""
        if value is None:
            self.data += _EMPTY_ABSTRACT_TYPE
            return
        ints = getattr(value, "intArray", _MISSING)
        doubles = getattr(value, "doubleArray", _MISSING)
        chars = getattr(value, "charArray", _MISSING)
        if ints is _MISSING and doubles is _MISSING and chars is _MISSING:
            raise TypeError(f"cannot send {value!r} ({type(value).__name__}) as an observation "
                            f"or action: return an rlglue.types.Observation / Action (or any "
                            f"object with intArray, doubleArray and charArray)")
        self.put_arrays(ints, doubles, chars)

    def put_arrays(self, ints, doubles, chars):
        """An abstract type from its three arrays (None or missing = empty)."""
        ints = () if ints is None or ints is _MISSING else ints
        doubles = () if doubles is None or doubles is _MISSING else doubles
        if chars is None or chars is _MISSING or (type(chars) is list and not chars):
            chars = b""
        else:
            chars = encode_chars(chars)
        num_ints, num_doubles, num_chars = len(ints), len(doubles), len(chars)
        if num_ints > MAX_COUNT or num_doubles > MAX_COUNT or num_chars > MAX_COUNT:
            raise ProtocolError(f"refusing to send an abstract type with (ints, doubles, chars) "
                                f"= {(num_ints, num_doubles, num_chars)}: more than "
                                f"{MAX_COUNT:,} of one kind, which RL-Glue cores refuse")
        data = self.data
        data += _COUNTS.pack(num_ints, num_doubles, num_chars)
        if num_ints:
            data += _pack_numbers("i", ">i4", ints, int, "intArray")
        if num_doubles:
            data += _pack_numbers("d", ">f8", doubles, float, "doubleArray")
        if num_chars:
            data += chars

    def put_reward_observation(self, value):
        """env_step's reply: int terminal, double reward, observation."""
        if not all(hasattr(value, name) for name in ("r", "o", "terminal")):
            raise TypeError(f"env_step returned {value!r} ({type(value).__name__}): return an "
                            f"rlglue.types.Reward_observation_terminal (reward r, observation "
                            f"o, terminal)")
        self.put_int(value.terminal)
        self.put_double(value.r)
        self.put_abstract_type(value.o)


class Reader:
    """Parses one received payload by offset; a short or over-long payload is a ProtocolError."""

    def __init__(self, payload=b"", what="payload", use_numpy=None):
        self.data = memoryview(bytes(payload))
        self.offset = 0
        self._what = what
        self.use_numpy = numpy_enabled() if use_numpy is None else use_numpy

    @property
    def what(self):
        """What the payload is, for messages; given as a text or a function giving it, so that
        a reader per frame need not format one that no error will show."""
        return self._what() if callable(self._what) else self._what

    @what.setter
    def what(self, what):
        self._what = what

    def _take(self, size, field):
        end = self.offset + size
        if end > len(self.data):
            raise ProtocolError(f"{self.what}: truncated {field}: needs {size} bytes at offset "
                                f"{self.offset}, only {len(self.data) - self.offset} left")
        start, self.offset = self.offset, end
        return start

    def get_int(self):
        return _INT.unpack_from(self.data, self._take(4, "int32"))[0]

    def get_uint(self):
        return _UINT.unpack_from(self.data, self._take(4, "uint32"))[0]

    def get_double(self):
        return _DOUBLE.unpack_from(self.data, self._take(8, "double"))[0]

    def get_reward_observation(self, cls):
        """env_step's reply, (terminal, reward, observation): int terminal, double reward, an
        abstract type as a new `cls`."""
        if self.offset + 12 <= len(self.data):
            terminal, reward = _TERMINAL_REWARD.unpack_from(self.data, self.offset)
            self.offset += 12
        else:  # the error of the first field cut short
            terminal, reward = self.get_int(), self.get_double()
        return terminal, reward, self.get_abstract_type(cls)

    def get_string(self):
        length = self.get_uint()
        start = self._take(length, f"string of {length} bytes")
        return bytes(self.data[start:self.offset]).decode(STRING_ENCODING, STRING_ERRORS)

    def get_abstract_type(self, cls):
        """A new `cls` instance (Observation, Action, RL_Abstract_Type) with the three arrays."""
        counts = _COUNTS.unpack_from(self.data, self._take(12, "abstract type counts"))
        num_ints, num_doubles, num_chars = counts
        if num_ints > MAX_COUNT or num_doubles > MAX_COUNT or num_chars > MAX_COUNT:
            raise ProtocolError(f"{self.what}: abstract type counts (ints, doubles, chars) = "
                                f"{counts}: more than {MAX_COUNT:,} of one kind, refusing")
        start = self.offset
        end = start + 4 * num_ints + 8 * num_doubles + num_chars
        if end > len(self.data):
            self._truncated_arrays(counts)
        result = cls()
        if num_ints:
            result.intArray = self._numbers(start, num_ints, "i", numpy.int32 if numpy else None)
            start += 4 * num_ints
        else:
            result.intArray = []
        if num_doubles:
            result.doubleArray = self._numbers(start, num_doubles, "d",
                                               numpy.float64 if numpy else None)
            start += 8 * num_doubles
        else:
            result.doubleArray = []
        result.charArray = list(bytes(self.data[start:end]).decode(CHAR_ENCODING)) if num_chars else []
        self.offset = end
        return result

    def _truncated_arrays(self, counts):
        """Raises for the first of the three arrays that the payload cuts short."""
        for count, size, name in zip(counts, (4, 8, 1), ("ints", "doubles", "chars")):
            self._take(size * count, f"{count} {name}")

    def _numbers(self, start, count, kind, numpy_type):
        """`count` (> 0) numbers at `start`; empty arrays stay [] even with numpy, as in the
        reference."""
        if self.use_numpy:
            wire_type = _NUMPY_INT if kind == "i" else _NUMPY_DOUBLE
            return numpy.frombuffer(self.data, wire_type, count, start).astype(numpy_type)
        if _ARRAY_DECODE and count > 64:
            values = array.array(kind)
            values.frombytes(self.data[start:start + count * values.itemsize])
            if _SWAP:
                values.byteswap()
            return values.tolist()
        return list(struct.unpack_from(f">{count}{kind}", self.data, start))

    def expect_end(self):
        left = len(self.data) - self.offset
        if left:
            raise ProtocolError(f"{self.what}: {left} unexpected trailing bytes after offset "
                                f"{self.offset}")
