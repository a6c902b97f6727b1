"""The terrain model in ONNX Runtime (no torch on board)."""

from onboard.infer.config import CudaOptions, InferConfig, ModelExpectation, TensorRTOptions
from onboard.infer.errors import (
    InferenceInputError,
    InferenceOutputError,
    ModelContractError,
    ModelError,
    ModelFileError,
    ModelMismatchError,
    ProviderError,
)
from onboard.infer.preprocess import stack_frames
from onboard.infer.session import ModelInfo, ModelSession

__all__ = [
    "CudaOptions", "InferConfig", "ModelExpectation", "TensorRTOptions", "InferenceInputError", "InferenceOutputError",
    "ModelContractError",
    "ModelError", "ModelFileError", "ModelMismatchError", "ProviderError", "stack_frames", "ModelInfo", "ModelSession",
]
