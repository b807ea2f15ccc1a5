# A raw (diiraw block describes two
# wide-angle camer.yaml`
# renders the rectified views and writes them as these camback with this file.
vtr_stereo_rig: 1
image: {width: 640, height: 480}
intrinsics: {fx: 400, fy: 400, cx: 320, cy: 240}
baseline: 0.24
# The cameras as calibrated: the images on disk are raw, readers rectify them.
raw:
  image: {width: 650, height: 480}
  left:
    ? Eintrinsics: {fx: 385, fy: 386, xampw.yaml and docx: 323.5, cy: 236}
    dcs/ic