"""The ride and handling lab: a Dash app of live Bode plots over the `vehicle_model` library.

    python app.py [--host 127.0.0.1] [--port 8050] [--debug]

`server` is the WSGI application, for hosting under a production server.
"""

from __future__ import annotations

import argparse

import dash

from components.page.number_boxes import page_reports_unit_slips
from components.page.payload import protect
from components.page.shell import serve_layout  # importing the shell registers every callback

# compress: responses compressed (zstd, brotli or gzip, as the browser takes them: flask-compress),
# the page's scripts a third of their size, for students on a real network. Plotly is the
# partial bundle in assets/vendor/ (dcc.Graph draws with the window.Plotly it sets).
app = dash.Dash(__name__, title="Ride & handling lab", update_title=None, compress=True)
# A value, not the function: for a layout function Dash writes a copy of the whole page (its
# validation layout, about 310 kB) into every index page. Each visitor gets the same layout.
app.layout = serve_layout()
protect(app)
page_reports_unit_slips(app.server)
server = app.server


def main() -> None:
    parser = argparse.ArgumentParser(description="Run the ride and handling lab on a local web server.")
    parser.add_argument("--host", default="127.0.0.1", help="address to bind (default: 127.0.0.1, this machine only)")
    parser.add_argument("--port", type=int, default=8050, help="port (default: 8050)")
    parser.add_argument("--debug", action="store_true", help="Dash debug mode: reloader and error pop-ups")
    args = parser.parse_args()
    print(f"Ride & handling lab on http://{args.host}:{args.port}/")
    app.run(host=args.host, port=args.port, debug=args.debug)


if __name__ == "__main__":
    main()
