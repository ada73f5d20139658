"""A file upload that checks the file's size in the browser, before it travels.

Panel's ``FileInput`` sends every chosen file, base64-encoded, over the page's
WebSocket; a file above the app's limit was refused only once it had arrived, and
one above the server's message limit dropped the connection. This widget reads
``File.size`` first: a file above ``max_bytes`` sends only its name and size, and
the app says which limit it broke. The server checks the size again (a page can
be made to lie).
"""

import base64

import param
from panel.custom import JSComponent


class SizedFileInput(JSComponent):
    """Choose (or drop) one file; ``received(name, data)`` or ``too_large(name, size)`` is called on the server.

    ``received`` returns True when it took the file; its name is then shown beside the button.
    """

    label = param.String(default="Upload", doc="Text of the button.")
    accept = param.String(default="", doc="File types offered, as for an <input accept>: '.png,.csv'.")
    max_bytes = param.Integer(default=15 * 2**20, bounds=(1, None), doc="Largest file sent [byte].")
    filename = param.String(default="", doc="Name of the last file received (shown beside the button).")

    _esm = """
    export function render({ model, el }) {
      const box = document.createElement("label");
      box.className = "sized-upload";
      const input = document.createElement("input");
      input.type = "file";
      input.accept = model.accept;
      const button = document.createElement("span");
      button.className = "sized-upload-button";
      button.textContent = model.label;
      const chosen = document.createElement("span");
      chosen.className = "sized-upload-name";
      chosen.textContent = model.filename || "or drop it here";
      model.on("filename", () => { chosen.textContent = model.filename || "or drop it here"; });
      function send(file) {
        if (!file) return;
        if (file.size > model.max_bytes) {  // refused here: only its name and size travel
          model.send_msg({name: file.name, size: file.size});
          return;
        }
        const reader = new FileReader();
        reader.onload = () => {
          const url = String(reader.result);
          model.send_msg({name: file.name, size: file.size, data: url.slice(url.indexOf(",") + 1)});
        };
        reader.readAsDataURL(file);
      }
      input.addEventListener("change", () => { send(input.files[0]); input.value = ""; });  // same file again fires
      box.addEventListener("dragover", (event) => { event.preventDefault(); box.classList.add("over"); });
      box.addEventListener("dragleave", () => box.classList.remove("over"));
      box.addEventListener("drop", (event) => {
        event.preventDefault();
        box.classList.remove("over");
        send(event.dataTransfer.files[0]);
      });
      box.append(input, button, chosen);
      return box;
    }
    """

    _stylesheets = ["""
    .sized-upload { display: flex; align-items: center; gap: 8px; width: 100%; cursor: pointer;
                    border: 1px dashed #adb5bd; border-radius: 4px; padding: 4px; box-sizing: border-box; }
    .sized-upload.over { border-color: #0d6efd; background: #e7f1ff; }
    .sized-upload input { display: none; }
    .sized-upload-button { background: #f8f9fa; border: 1px solid #ced4da; border-radius: 4px; padding: 4px 10px;
                           white-space: nowrap; }
    .sized-upload-name { overflow: hidden; text-overflow: ellipsis; white-space: nowrap; color: #495057; }
    """]

    def __init__(self, received, too_large, **params):
        super().__init__(**params)
        self._received = received
        self._too_large = too_large

    def _handle_msg(self, message):
        if not isinstance(message, dict):
            return
        name = str(message.get("name") or "upload")
        size = message.get("size")
        data = message.get("data")
        if data is None:
            self._too_large(name, size if isinstance(size, (int, float)) else 0)
            return
        try:
            content = base64.b64decode(str(data), validate=True)
        except ValueError:
            content = b""  # the receiver refuses an empty file by name
        if self._received(name, content):  # a refused file is not shown as the one in use
            self.filename = name
