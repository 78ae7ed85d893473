"""A lamsa_context: the plugin registry and the messages of what was done
through it."""
import ctypes

from . import _lib
from ._errors import Message, ModelError


class Context:
    """Owns a lamsa_context.  plugin_path: ':'-separated directories (or a
    list of them) searched before $LAMSA_PLUGIN_PATH and the installed
    plugins, as the command's --plugin-path."""

    def __init__(self, plugin_path=None):
        if plugin_path is not None and not isinstance(plugin_path, str):
            plugin_path = ":".join(str(p) for p in plugin_path)
        arg = None if plugin_path is None else str(plugin_path).encode()
        self.handle = _lib.engine.lamsa_context_new(arg)
        if not self.handle:
            raise MemoryError("lamsa_context_new")

    def close(self):
        if self.handle:
            _lib.engine.lamsa_context_free(self.handle)
            self.handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        self.close()

    def message_count(self):
        return _lib.engine.lamsa_message_count(self.handle)

    def messages(self, first=0):
        """Messages from index `first` on, as lamsa.Message."""
        out = []
        for i in range(first, self.message_count()):
            is_error, line, column = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
            file = ctypes.c_char_p()
            body = _lib.engine.lamsa_message_parts(self.handle, i, ctypes.byref(is_error),
                                                   ctypes.byref(file), ctypes.byref(line),
                                                   ctypes.byref(column))
            out.append(Message("error" if is_error.value else "warning",
                               _lib.text(file.value), line.value, column.value,
                               _lib.text(body)))
        return out

    def error(self, first=0, fallback="lamsa: the call failed"):
        """A ModelError of the messages from `first` on."""
        return ModelError(self.messages(first), fallback)
