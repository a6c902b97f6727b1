"""Typed errors of the model session: the daemon tells a bad file from a wrong model from a bad call."""

from __future__ import annotations


class ModelError(Exception):
    """A model file that cannot be used. `path` is the file, `reason` one line for the log."""

    def __init__(self, path: str, reason: str):
        super().__init__(f"{path}: {reason}")
        self.path = path
        self.reason = reason


class ModelFileError(ModelError):
    """Missing, unreadable, truncated or corrupt .onnx (ONNX Runtime cannot parse or load it)."""


class ModelContractError(ModelError):
    """A loadable model that breaks the model contract: missing or extra inputs, wrong shapes,
    wrong types, missing or malformed metadata."""


class ModelMismatchError(ModelContractError):
    """A valid model, but not the one this configuration expects (other classes, horizon,
    variant, history or image size)."""


class ProviderError(ModelError):
    """None of the configured execution providers is available (or a required one is missing)."""


class InferenceInputError(ValueError):
    """A call with inputs that do not fit the loaded model (shape, dtype, missing image)."""


class InferenceOutputError(ValueError):
    """The model answered with something that is not a probability per class: non-finite values,
    negative ones, rows that do not sum to 1, or the wrong shape. The pilot brakes on it."""
