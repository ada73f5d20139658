"""The size-checking upload's server side: what a page sends becomes a call, and a lying page is still refused."""

import base64

import pytest

from dashboard.state import MAX_UPLOAD_BYTES, AppState
from dashboard.upload import SizedFileInput


class Calls:
    """Records what the widget hands on; ``accept`` is what ``received`` answers."""

    def __init__(self):
        self.accept, self.received, self.too_large = True, [], []

    def widget(self):
        return SizedFileInput(lambda name, data: self.received.append((name, data)) or self.accept,
                              lambda name, size: self.too_large.append((name, size)), label="Tread image")


@pytest.fixture
def calls():
    return Calls()


def test_a_file_the_page_read_arrives_as_its_bytes_and_its_name_is_shown(calls):
    widget = calls.widget()
    widget._handle_msg({"name": "tread.png", "size": 3, "data": base64.b64encode(b"abc").decode()})
    assert calls.received == [("tread.png", b"abc")] and calls.too_large == []
    assert widget.filename == "tread.png"


def test_a_file_the_receiver_refuses_is_not_shown_as_in_use(calls):
    calls.accept = False
    widget = calls.widget()
    widget._handle_msg({"name": "bad.png", "size": 3, "data": base64.b64encode(b"abc").decode()})
    assert calls.received == [("bad.png", b"abc")] and widget.filename == ""


def test_a_file_refused_in_the_page_sends_only_its_name_and_size(calls):
    widget = calls.widget()
    widget._handle_msg({"name": "big.tif", "size": 64 * 2**20})
    assert calls.too_large == [("big.tif", 64 * 2**20)] and calls.received == []
    assert widget.filename == ""


@pytest.mark.parametrize("message", [None, "text", 3, [1, 2]])
def test_a_message_that_is_not_an_upload_is_ignored(calls, message):
    calls.widget()._handle_msg(message)
    assert calls.received == [] and calls.too_large == []


def test_data_that_is_not_base64_arrives_empty_and_the_app_refuses_it_by_name():
    messages = []
    state = AppState(notify=messages.append)
    design = state.design
    widget = SizedFileInput(state.upload_tread_image, state.refuse_large_upload)
    widget._handle_msg({"name": "odd.png", "size": 4, "data": "not base64 !"})
    assert state.last_error == "upload: odd.png is empty" and messages[-1] == state.last_error
    assert state.design is design and widget.filename == ""


def test_a_page_that_lies_about_the_size_is_refused_by_the_server_with_the_limit():
    state = AppState(notify=lambda message: None)
    design = state.design
    widget = SizedFileInput(state.upload_road_file, state.refuse_large_upload)
    data = base64.b64encode(bytes(MAX_UPLOAD_BYTES + 1)).decode()
    widget._handle_msg({"name": "road.npy", "size": 10, "data": data})
    assert state.last_error == "upload: road.npy is 15.0 MB, above the 15 MB limit"
    assert state.design is design and widget.filename == ""
