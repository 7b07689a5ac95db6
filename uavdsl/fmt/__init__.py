"""The canonical layout of mission files (``uavdsl fmt``); see :mod:`uavdsl.fmt.formatter`."""

from uavdsl.fmt.formatter import FormatError, format_source, format_text, meaning

__all__ = ["FormatError", "format_source", "format_text", "meaning"]
