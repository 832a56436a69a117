#!/usr/bin/python3
"""Makes the photographs of data/photos/ from the copies Debian's python3-skimage ships
(/usr/lib/python3/dist-packages/skimage/data): each scaled to 512 pixels on its long side
(skimage.transform.rescale: area-averaged when shrinking, cubic when enlarging), grey made RGB,
saved as 8-bit RGB PNG. Run it again to check the files: it writes the same bytes."""
import os, sys
import numpy as np
import skimage.io
import skimage.transform

SOURCE = "/usr/lib/python3/dist-packages/skimage/data"
PHOTOS = ["astronaut.png", "camera.png", "chelsea.png", "coffee.png", "rocket.jpg",
          "retina.jpg", "hubble_deep_field.jpg"]

def main(out):
    for name in PHOTOS:
        a = skimage.io.imread(os.path.join(SOURCE, name))
        if a.ndim == 2:
            a = np.stack([a] * 3, axis=-1)
        a = a[..., :3].astype(np.float64) / 255.0
        s = 512.0 / max(a.shape[:2])
        if s != 1.0:
            a = skimage.transform.rescale(a, s, channel_axis=2, anti_aliasing=s < 1.0, order=1 if s < 1.0 else 3)
        a = np.clip(np.round(a * 255.0), 0, 255).astype(np.uint8)
        base = os.path.splitext(name)[0]
        skimage.io.imsave(os.path.join(out, base + ".png"), a, check_contrast=False)
        print(base, a.shape[1], "x", a.shape[0])

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
