# SPDX-License-Identifier: MIT
"""The package's exceptions (docs/python.md, "Errors"): the extension module raises them at its
edge, driver statuses as DriverError naming the status, scene and volume problems as SceneError
with the message the CLI prints."""


class Error(Exception):
    """Any failure of the virtual platform, the driver or a scene."""


class DriverError(Error):
    """A driver call returned a status other than RV_OK.

    call: the driver call ("set_view", or the CLI's step name: "view", "upload", ...);
    status: the status's name ("RV_ERR_BAD_VIEW"); code: its number; text: rv_status_str's text.
    """

    def __init__(self, call: str, status: str, code: int, text: str):
        super().__init__(f"{call}: {status}: {text}")
        self.call = call
        self.status = status
        self.code = code
        self.text = text

    def __reduce__(self):  # picklable, so that a Dask task's error reaches the client
        return (DriverError, (self.call, self.status, self.code, self.text))


class SceneError(Error, ValueError):
    """A scene or volume the CLI would refuse, with the CLI's message (the key or file named)."""

