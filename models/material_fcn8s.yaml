# Written by scripts/train_segmentation with models/material_fcn8s.onnx.
classes: [floor, metal_frame, board, sponge, debris, robot, unknown]
mean: [154.9459, 151.8738, 140.1739]   # RGB [0, 255]
scale: 0.017641   # input = (pixel - mean) * scale
input_width: 320
input_height: 256
