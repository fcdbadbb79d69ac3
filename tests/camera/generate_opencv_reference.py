#!/usr/bin/python3
"""Generate tests/camera/opencv_reference.txt: cv::projectPoints of a grid of camera-frame points for a
few coefficient sets (rational k1..k6, tangential p1 p2, thin prism s1..s4), rvec = tvec = 0, and
cv::fisheye::projectPoints (Kannala-Brandt k1..k4) for two fisheye sets.
Run once with Debian's python3-opencv (apt-get install python3-opencv); the test reads the table only.
Usage: /usr/bin/python3 generate_opencv_reference.py > opencv_reference.txt
"""
import numpy as np
import cv2

SETS = [
    # fx, fy, cx, cy, then distCoeffs in OpenCV order k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4
    (1200.0, 1180.0, 640.5, 480.25, [-0.28, 0.09, 1.2e-3, -8.0e-4, -0.012, 0, 0, 0, 0, 0, 0, 0]),
    (900.0, 905.0, 512.0, 384.0, [0.12, -0.05, -2.0e-3, 1.5e-3, 0.01, 0.08, -0.03, 0.004, 0, 0, 0, 0]),
    (1500.0, 1500.0, 1000.0, 750.0, [-0.2, 0.05, 5e-4, 3e-4, -0.004, 0.02, 0.003, -0.001, 1.5e-3, -4e-4, -1e-3, 2.5e-4]),
]

FISHEYE_SETS = [
    (320.0, 321.0, 500.0, 500.0, [-0.013, 0.0018, -0.0005, 0.0001]),
    (280.0, 280.0, 640.0, 512.0, [0.05, -0.01, 0.002, -0.0003]),
]

def main():
    print("# cv::projectPoints reference (OpenCV %s), rvec = tvec = 0" % cv2.__version__)
    print("# set <id> fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4")
    print("# pt <id> X Y Z u v")
    xs = np.linspace(-0.55, 0.55, 7)
    ys = np.linspace(-0.4, 0.4, 5)
    for i, (fx, fy, cx, cy, d) in enumerate(SETS):
        print("set %d %s" % (i, " ".join("%.17g" % v for v in [fx, fy, cx, cy] + d)))
        pts = []
        for k, y in enumerate(ys):
            for j, x in enumerate(xs):
                z = 2.0 + 0.25 * ((j + k) % 3)
                pts.append([x * z, y * z, z])
        pts = np.array(pts, dtype=np.float64).reshape(-1, 1, 3)
        K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]], dtype=np.float64)
        uv, _ = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), K, np.array(d, dtype=np.float64))
        for p, q in zip(pts.reshape(-1, 3), uv.reshape(-1, 2)):
            print("pt %d %.17g %.17g %.17g %.17g %.17g" % (i, p[0], p[1], p[2], q[0], q[1]))
    print("# fisheye <id> fx fy cx cy k1 k2 k3 k4   (cv::fisheye, alpha = 0)")
    print("# fpt <id> X Y Z u v")
    for i, (fx, fy, cx, cy, d) in enumerate(FISHEYE_SETS):
        print("fisheye %d %s" % (i, " ".join("%.17g" % v for v in [fx, fy, cx, cy] + d)))
        pts = []
        for k in range(5):
            for j in range(7):
                ang = 0.2 + 1.35 * j / 6.0  # incidence angle up to 1.55 rad (89 deg)
                az = 0.4 + 1.1 * k
                pts.append([np.sin(ang) * np.cos(az), np.sin(ang) * np.sin(az), np.cos(ang)])
        pts = np.array(pts, dtype=np.float64).reshape(1, -1, 3)
        K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]], dtype=np.float64)
        uv, _ = cv2.fisheye.projectPoints(pts, np.zeros((3, 1)), np.zeros((3, 1)), K, np.array(d, dtype=np.float64))
        for p, q in zip(pts.reshape(-1, 3), uv.reshape(-1, 2)):
            print("fpt %d %.17g %.17g %.17g %.17g %.17g" % (i, p[0], p[1], p[2], q[0], q[1]))

if __name__ == "__main__":
    main()
