"""Route the log messages of FMU instances to Python ``logging``.

fmpy's default callbacks print to stdout. Here every message goes to the logger
``master.fmu.<instance name>`` at the level that matches its fmi2Status, and the last
messages of each instance are kept so that an error report can quote the FMU's own words.
"""

from __future__ import annotations

import logging
from collections import deque
from ctypes import byref

from fmpy.fmi2 import calloc as _calloc
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi2 import free as _free
from fmpy.logging import addLoggerProxy

LEVELS = {0: logging.INFO, 1: logging.WARNING, 2: logging.WARNING, 3: logging.ERROR,
          4: logging.CRITICAL, 5: logging.INFO}
STATUS_NAMES = ("ok", "warning", "discard", "error", "fatal", "pending")


class FmuLog:
    """Callbacks for one FMU instance, plus the recent messages it logged."""

    def __init__(self, instance_name: str, keep: int = 20):
        self.instance_name = instance_name
        self.messages: deque[tuple[int, str]] = deque(maxlen=keep)
        self.logger = logging.getLogger(f"master.fmu.{instance_name}")
        self.callbacks = fmi2CallbackFunctions()
        # keep references to the ctypes function objects: they must outlive the instance
        self._log_function = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.logger = self._log_function
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(_free)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, environment, instance_name, status, category, message) -> None:
        text = message.decode("utf-8", "replace") if message else ""
        self.messages.append((status, text))
        self.logger.log(LEVELS.get(status, logging.ERROR), "[%s] %s", self.instance_name, text)

    def errors(self) -> list[str]:
        """Messages logged with status warning or worse, oldest first."""
        return [text for status, text in self.messages if status >= 1]
