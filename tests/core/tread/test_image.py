"""Tread-image decoding, its header limits and the physical scale (thresholds and depth maps: test_thresholds)."""

import struct
import zlib

import imageio.v3 as iio
import numpy as np
import pytest
import tifffile

from core.errors import TreadexError
from core.tread.image import MAX_PIXELS, decode_tread_image, image_shape, image_to_grey, pixel_size
from core.tread.segmentation import contact_mask


def pattern_u8():
    """20 x 30 image: left 12 columns black (groove), the rest white."""
    image = np.full((20, 30), 255, dtype=np.uint8)
    image[:, :12] = 0
    return image


def write(path, pixels):
    if path.suffix in (".tif", ".tiff"):
        tifffile.imwrite(path, pixels)
    else:
        iio.imwrite(path, pixels)
    return path


class TestDecode:
    @pytest.mark.parametrize("suffix", [".png", ".bmp", ".tif", ".jpg"])
    def test_grey_8bit_formats(self, tmp_path, suffix):
        image = decode_tread_image(write(tmp_path / f"x{suffix}", pattern_u8()))
        assert image.shape == (20, 30) and image.bit_depth == 8
        tolerance = 0.1 if suffix == ".jpg" else 0.0  # JPEG is lossy at the edge
        assert np.all(image.grey[:, :10] <= tolerance) and np.all(image.grey[:, 14:] >= 1 - tolerance)
        assert image.opaque.all()

    @pytest.mark.parametrize("suffix", [".png", ".tif"])
    def test_grey_16bit(self, tmp_path, suffix):
        pixels = (pattern_u8().astype(np.uint16) * 257)
        pixels[0, 0] = 32768
        image = decode_tread_image(write(tmp_path / f"x{suffix}", pixels))
        assert image.bit_depth == 16
        assert image.grey[0, 0] == pytest.approx(32768 / 65535)
        assert image.grey[0, 20] == 1.0

    @pytest.mark.parametrize("suffix", [".png", ".bmp", ".jpg", ".tif"])
    def test_rgb(self, tmp_path, suffix):
        rgb = np.stack([pattern_u8()] * 3, axis=-1)
        image = decode_tread_image(write(tmp_path / f"x{suffix}", rgb))
        assert image.shape == (20, 30)
        assert image.grey[5, 25] == pytest.approx(1.0, abs=0.05)
        assert image.grey[5, 2] == pytest.approx(0.0, abs=0.05)

    def test_rgb_uses_luma_weights(self):
        # skimage.color.rgb2gray documents Y = 0.2125 R + 0.7154 G + 0.0721 B (BT.709 luma)
        image = image_to_grey(np.array([[[0, 255, 0], [255, 0, 0], [0, 0, 255]]], dtype=np.uint8))
        assert image.grey[0].tolist() == pytest.approx([0.7154, 0.2125, 0.0721], abs=1e-6)

    def test_rgba_transparent_is_groove(self, tmp_path):
        rgba = np.full((10, 10, 4), 255, dtype=np.uint8)
        rgba[:, :4, 3] = 0  # transparent white: still groove
        image = decode_tread_image(write(tmp_path / "x.png", rgba))
        assert not image.opaque[:, :4].any() and image.opaque[:, 4:].all()
        mask, _ = contact_mask(image, threshold=0.5)
        assert not mask[:, :4].any() and mask[:, 4:].all()

    def test_grey_alpha(self, tmp_path):
        la = np.full((6, 6, 2), 255, dtype=np.uint8)
        la[:3, :, 1] = 10
        image = decode_tread_image(write(tmp_path / "x.png", la))
        assert image.opaque.sum() == 18

    def test_bool_png(self, tmp_path):
        pixels = pattern_u8() > 0
        image = decode_tread_image(write(tmp_path / "x.png", pixels))
        assert image.grey.max() == 1.0 and image.grey.min() == 0.0

    def test_palette_png(self, tmp_path):
        from PIL import Image

        index = np.zeros((6, 8), dtype=np.uint8)
        index[:, 4:] = 1
        image = Image.fromarray(index).convert("P")
        image.putpalette([0, 0, 0, 255, 255, 255])
        image.save(tmp_path / "p.png")
        grey = decode_tread_image(tmp_path / "p.png").grey
        assert grey[:, :4].max() == 0.0 and grey[:, 4:].min() == 1.0  # white is exactly 1

    def test_signed_integer_tiff(self, tmp_path):
        tifffile.imwrite(tmp_path / "s.tif", np.array([[0, 16384, 32767]], dtype=np.int16))
        assert decode_tread_image(tmp_path / "s.tif").grey[0].tolist() == pytest.approx([0, 0.5, 1], abs=1e-4)
        tifffile.imwrite(tmp_path / "n.tif", np.array([[-1, 5]], dtype=np.int16))
        with pytest.raises(TreadexError, match="negative"):
            decode_tread_image(tmp_path / "n.tif")

    def test_float_outside_unit_range(self):
        with pytest.raises(TreadexError, match=r"outside \[0, 1\]"):
            image_to_grey(np.array([[0.0, 2.0]]))

    def test_bad_layout(self):
        with pytest.raises(TreadexError, match="pixel layout"):
            image_to_grey(np.zeros((4, 4, 5), dtype=np.uint8))


class TestBadFiles:
    def test_missing(self, tmp_path):
        with pytest.raises(TreadexError, match="file not found"):
            decode_tread_image(tmp_path / "none.png")

    def test_empty(self, tmp_path):
        (tmp_path / "e.png").write_bytes(b"")
        with pytest.raises(TreadexError, match="empty file"):
            decode_tread_image(tmp_path / "e.png")

    def test_not_an_image(self, tmp_path):
        (tmp_path / "t.png").write_text("this is text, not pixels\n")
        with pytest.raises(TreadexError, match="not an image"):
            decode_tread_image(tmp_path / "t.png")

    def test_truncated_png(self, tmp_path):
        noise = np.random.default_rng(1).integers(0, 255, (64, 64), dtype=np.uint8)
        data = write(tmp_path / "ok.png", noise).read_bytes()
        (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
        with pytest.raises(TreadexError, match="cannot decode|cannot read"):
            decode_tread_image(tmp_path / "cut.png")

    def test_corrupt_tiff(self, tmp_path):
        (tmp_path / "c.tif").write_bytes(b"II*\x00" + b"\xff" * 20)
        with pytest.raises(TreadexError, match="TIFF"):
            decode_tread_image(tmp_path / "c.tif")

    def test_unsupported_format(self, tmp_path):
        iio.imwrite(tmp_path / "x.gif", pattern_u8())
        with pytest.raises(TreadexError, match="unsupported format GIF"):
            decode_tread_image(tmp_path / "x.gif")

    def test_decompression_bomb_header_checked_before_decoding(self, tmp_path):
        # A valid 8x8 PNG whose header claims 100000 x 100000 pixels: the limit
        # must trip on the header (decoding would need 10 GB).
        data = bytearray(write(tmp_path / "small.png", np.zeros((8, 8), dtype=np.uint8)).read_bytes())
        assert data[12:16] == b"IHDR"
        data[16:24] = struct.pack(">II", 100_000, 100_000)
        data[29:33] = struct.pack(">I", zlib.crc32(bytes(data[12:29])))
        (tmp_path / "bomb.png").write_bytes(bytes(data))
        with pytest.raises(TreadexError, match="too large|above the limit"):
            decode_tread_image(tmp_path / "bomb.png")

    def test_pixel_limit_is_documented_and_configurable(self, tmp_path):
        assert MAX_PIXELS == 36_000_000
        path = write(tmp_path / "x.png", pattern_u8())
        assert image_shape(path) == (20, 30)
        with pytest.raises(TreadexError, match="600 pixels, above the limit of 599"):
            decode_tread_image(path, max_pixels=599)
        assert decode_tread_image(path, max_pixels=600).shape == (20, 30)

    def test_big_tiff_header(self, tmp_path):
        path = tmp_path / "big.tif"
        tifffile.imwrite(path, shape=(7000, 7000), dtype=np.uint8)  # written without allocating
        with pytest.raises(TreadexError, match="above the limit"):
            decode_tread_image(path)


class TestScale:
    def test_width_gives_square_pixels(self):
        assert pixel_size((100, 400), width=200e-3) == pytest.approx((0.5e-3, 0.5e-3))

    def test_width_and_length(self):
        assert pixel_size((100, 400), width=200e-3, length=25e-3) == pytest.approx((0.25e-3, 0.5e-3))

    def test_length_only_and_resolution(self):
        assert pixel_size((100, 400), length=50e-3) == pytest.approx((0.5e-3, 0.5e-3))
        assert pixel_size((100, 400), resolution=4000) == pytest.approx((0.25e-3, 0.25e-3))

    @pytest.mark.parametrize(
        "kwargs, message",
        [({}, "give the image"), ({"width": -2e-3}, "width"), ({"resolution": 0}, "resolution"),
         ({"resolution": 4000, "width": 10e-3}, "not both")],
    )
    def test_bad_scale(self, kwargs, message):
        with pytest.raises(TreadexError, match=message):
            pixel_size((10, 10), **kwargs)

    def test_a_scale_past_the_design_range_is_refused_by_the_pixel_check(self):
        # a script may pass what the design's range refuses: the pixel size is still checked
        with pytest.raises(TreadexError, match=r"width: 1e-300 m over 200 pixels gives a 5e-30[0-9] mm pixel; a tread "
                                               r"image's pixel must lie between 0.001 and 50 mm"):
            pixel_size((20, 200), width=1e-300)


class TestDecodeBudget:
    """Every dimension of the decoded array counts, read from the header before decoding."""

    @pytest.mark.parametrize("layout", ["planar", "volume", "pages"])
    def test_planes_and_volumes_count_before_decoding(self, tmp_path, monkeypatch, layout):
        import tifffile

        import core.tread.image as module

        path = tmp_path / f"{layout}.tif"
        if layout == "planar":  # (samples, rows, cols): the old check saw 64 x 200 "pixels"
            tifffile.imwrite(path, np.zeros((64, 200, 300), np.uint8), planarconfig="separate")
        elif layout == "volume":
            tifffile.imwrite(path, np.zeros((64, 200, 300), np.uint8), volumetric=True)
        else:  # one 200 x 300 page decoded of many
            tifffile.imwrite(path, np.zeros((64, 200, 300), np.uint8))
        plane, size, shape = module.decoded_layout(path)
        assert plane == (200, 300)
        assert size == (200 * 300 if layout == "pages" else 64 * 200 * 300)
        monkeypatch.setattr(module, "MAX_DECODED_BYTES", 200 * 300 * 8)
        if layout == "pages":
            assert decode_tread_image(path).shape == (200, 300)
        else:
            with pytest.raises(TreadexError, match=r"decodes to 64 x 200 x 300 values .* above the limit"):
                decode_tread_image(path)

    def test_channels_and_bit_depth_count(self, tmp_path):
        import core.tread.image as module

        path = tmp_path / "rgba16.tif"
        import tifffile

        tifffile.imwrite(path, np.zeros((10, 20, 4), np.uint16))
        assert module.decoded_layout(path)[1] == 10 * 20 * 4 * 2
        png = tmp_path / "rgba.png"
        iio.imwrite(png, np.zeros((10, 20, 4), np.uint8))
        assert module.decoded_layout(png) == ((10, 20), 10 * 20 * 4, (10, 20, 4))
        with pytest.raises(TreadexError, match="above the limit of 0 MB"):
            module.check_decoded_size(png, max_bytes=100)
