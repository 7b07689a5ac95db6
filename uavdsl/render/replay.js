/* The uavdsl replay: steps through an embedded simulation trace (docs/trace-format.md).
 *
 * Everything it needs is in the page: the trace and the map layout computed by
 * Python (uavdsl/render/replay.py) in #replay-data, the static map as inline SVG.
 * Pixel positions of fixed nodes and UAV markers come from Python; the only
 * geometry done here is placing grid points through the same viewport formula.
 *
 * State is exposed for tests and links: body[data-step], #step-label, and every
 * UAV marker as <g class="uav" data-uav data-x data-y data-status>. The URL
 * fragment is read at load and on hashchange: #step=N, play=1, and
 * keys=ArrowRight,ArrowLeft (keys pressed in order once the page is ready).
 */
(function () {
  "use strict";

  var data = JSON.parse(document.getElementById("replay-data").textContent);
  var trace = data.trace;
  var layout = data.layout;
  var steps = trace.steps;
  var last = steps.length - 1;
  var svg = document.getElementById("map");
  var NS = svg.namespaceURI;
  var dynamic = document.getElementById("dynamic");
  var slider = document.getElementById("slider");
  var label = document.getElementById("step-label");
  var playButton = document.getElementById("play");
  var speed = document.getElementById("speed");
  var current = -1;
  var timer = null;

  function svgEl(tag, attrs, text) {
    var e = document.createElementNS(NS, tag);
    Object.keys(attrs).forEach(function (k) { e.setAttribute(k, String(attrs[k])); });
    if (text !== undefined) { e.textContent = text; }
    return e;
  }

  function htmlEl(tag, attrs, text) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, String(attrs[k])); });
    if (text !== undefined) { e.textContent = text; }
    return e;
  }

  function orDash(v) { return v === null || v === undefined ? "-" : String(v); }

  function fmt(v) { return String(Math.round(v * 100) / 100); }

  /* Grid point -> pixel, exactly as uavdsl.render.layout.Viewport.px. */
  function gridPx(p) {
    var v = layout.viewport;
    return [v.left + (p[0] - v.min_x) * v.scale, v.top + (v.max_y - p[1]) * v.scale];
  }

  function placeLabel(p) {
    var key = p[0] + "," + p[1];
    return layout.labels[key] || "(" + p[0] + ", " + p[1] + ")";
  }

  /* Pixel position of a radio node at step s: fixed nodes never move. */
  function nodePx(name, s) {
    return layout.nodes[name] || layout.frames[s][name];
  }

  function cross(x, y, r) {
    return svgEl("path", {
      "class": "down-cross",
      d: "M" + fmt(x - r) + " " + fmt(y - r) + "L" + fmt(x + r) + " " + fmt(y + r) +
        "M" + fmt(x - r) + " " + fmt(y + r) + "L" + fmt(x + r) + " " + fmt(y - r)
    });
  }

  function polyline(cls, pts, colour, k, n) {
    var d = (k - (n - 1) / 2) * 3;
    var text = pts.map(function (p) {
      var q = gridPx(p);
      return fmt(q[0] + d) + "," + fmt(q[1] + d);
    }).join(" ");
    return svgEl("polyline", { "class": cls, points: text, stroke: colour });
  }

  /* The path an agent intends to fly from step s on: its latest replan, else the mission plan. */
  function intended(uav, s) {
    for (var t = s; t >= 0; t--) {
      var a = steps[t].agents[uav];
      if (a && a.replanned && a.plan.length) { return a.plan.slice(Math.min(s - t, a.plan.length - 1)); }
    }
    var plan = trace.header.plan[uav] || [];
    return plan.slice(Math.min(s, Math.max(plan.length - 1, 0)));
  }

  function drawMap(s) {
    var rec = steps[s];
    var down = {};
    rec.down.forEach(function (n) { down[n] = true; });
    Array.prototype.forEach.call(svg.querySelectorAll("[data-node]"), function (e) {
      var isFixedNode = e.classList.contains("relay") || e.classList.contains("base") ||
        e.classList.contains("range");
      if (isFixedNode) { e.classList.toggle("down", !!down[e.getAttribute("data-node")]); }
    });
    while (dynamic.firstChild) { dynamic.removeChild(dynamic.firstChild); }
    var n = layout.uavs.length;
    layout.uavs.forEach(function (u, k) {
      var trail = [];
      for (var t = 0; t <= s; t++) { trail.push(steps[t].uavs[u].at); }
      var intent = intended(u, s);
      if (intent.length > 1) { dynamic.appendChild(polyline("intent", intent, layout.colours[u], k, n)); }
      if (trail.length > 1) { dynamic.appendChild(polyline("trail", trail, layout.colours[u], k, n)); }
    });
    /* The unreliable network (docs/network.md): a link's width grows with the
       messages it carried at this step (both directions), red when some were
       lost; each node's queue is written next to it as "q N". */
    var net = rec.network;
    var carried = {};
    if (net) {
      net.loads.forEach(function (l) {
        var key = [l[0], l[1]].sort().join(" ");
        var c = carried[key] || (carried[key] = { sent: 0, lost: 0 });
        c.sent += l[2];
        c.lost += l[3];
      });
    }
    rec.links.forEach(function (pair) {
      var a = nodePx(pair[0], s);
      var b = nodePx(pair[1], s);
      var c = carried[pair[0] + " " + pair[1]] || { sent: 0, lost: 0 };
      var attrs = {
        "class": "link" + (c.sent ? " loaded" : "") + (c.lost ? " lossy" : ""),
        "data-link": pair[0] + " " + pair[1],
        x1: fmt(a[0]), y1: fmt(a[1]), x2: fmt(b[0]), y2: fmt(b[1])
      };
      if (net) {
        attrs["data-sent"] = c.sent;
        attrs["data-lost"] = c.lost;
        attrs["stroke-width"] = fmt(1.6 + 1.4 * Math.log(1 + c.sent) / Math.LN2);
      }
      dynamic.appendChild(svgEl("line", attrs));
    });
    if (net) {
      Object.keys(net.queues).forEach(function (name) {
        var q = svgEl("text", {
          "class": "queue", "data-node": name, "data-queue": net.queues[name],
          x: fmt(nodePx(name, s)[0] + 6), y: fmt(nodePx(name, s)[1] - 6)
        }, "q " + net.queues[name]);
        dynamic.appendChild(q);
      });
    }
    Object.keys(layout.nodes).forEach(function (name) {
      if (down[name]) {
        var p = layout.nodes[name];
        dynamic.appendChild(cross(p[0], p[1], layout.symbol * 1.2));
      }
    });
    var r = layout.marker;
    layout.uavs.forEach(function (u) {
      var state = rec.uavs[u];
      var p = layout.frames[s][u];
      var colour = layout.colours[u];
      var g = svgEl("g", {
        "class": "uav", "data-uav": u, "data-x": state.at[0], "data-y": state.at[1],
        "data-status": state.status, "data-radio": state.radio ? "up" : "down"
      });
      var hollow = state.status === "aborted" || state.status === "lost-link";
      g.appendChild(svgEl("circle", {
        cx: fmt(p[0]), cy: fmt(p[1]), r: r,
        fill: state.status === "lost" ? "#9a9a9a" : (hollow ? "#ffffff" : colour),
        stroke: hollow ? colour : "#ffffff", "stroke-width": hollow ? 2 : 1.5
      }));
      if (!state.radio || state.status === "lost") { g.appendChild(cross(p[0], p[1], r * 0.9)); }
      g.appendChild(svgEl("text", {
        x: fmt(p[0] - r - 2), y: fmt(p[1] + 4), fill: colour, "text-anchor": "end",
        "font-size": 11
      }, u));
      dynamic.appendChild(g);
    });
    Object.keys(rec.holders).forEach(function (name) {
      var ts = rec.holders[name];
      if (!ts.length) { return; }
      var p = nodePx(name, s);
      var below = layout.nodes[name] ? layout.symbol + 9 : r + 10;
      dynamic.appendChild(svgEl("text", {
        "class": "holding", "data-node": name, x: fmt(p[0] + 4), y: fmt(p[1] + below)
      }, ts.join(" ")));
    });
  }

  function row(table, cells, cls) {
    var tr = htmlEl("tr", cls ? { "class": cls } : {});
    cells.forEach(function (c) {
      var td = htmlEl("td");
      if (typeof c === "string") { td.textContent = c; } else { td.appendChild(c); }
      tr.appendChild(td);
    });
    table.appendChild(tr);
  }

  function drawPanel(s) {
    var rec = steps[s];
    var base = document.getElementById("base-status");
    var got = rec.base_pictures;
    base.textContent = "";
    base.appendChild(htmlEl("div", { id: "base-pictures", "data-count": got.length },
      "has " + (got.length ? got.join(", ") : "no pictures") + " (" + got.length + " of " +
      layout.targets.length + ")"));
    var received = Object.keys(rec.received).map(function (t) {
      return t + " at step " + rec.received[t];
    });
    if (received.length) { base.appendChild(htmlEl("div", { "class": "muted" }, "received " + received.join(", "))); }

    var table = document.getElementById("uav-table");
    table.textContent = "";
    row(table, ["", "at", "status", "radio", "pictures"]);
    layout.uavs.forEach(function (u) {
      var st = rec.uavs[u];
      var name = htmlEl("span");
      name.appendChild(htmlEl("span", { "class": "swatch", style: "background:" + layout.colours[u] }));
      name.appendChild(document.createTextNode(u));
      row(table, [name, placeLabel(st.at), st.status, st.radio ? "up" : "down",
        st.pictures.join(" ") || "-"], "status-" + st.status + (st.radio ? "" : " radio-off"));
    });

    var holders = document.getElementById("holders");
    holders.textContent = "";
    Object.keys(rec.holders).forEach(function (n) {
      if (rec.holders[n].length) {
        row(holders, [n + (rec.down.indexOf(n) >= 0 ? " (down)" : ""), rec.holders[n].join(" ")]);
      }
    });
    if (!holders.children.length) { row(holders, ["nobody holds a picture yet"]); }

    var netBox = document.getElementById("network-status");
    if (netBox) {
      netBox.textContent = "";
      var nrec = rec.network;
      if (!nrec) {
        netBox.appendChild(htmlEl("div", { "class": "muted" }, "ideal network: nothing is lost or queued"));
      } else {
        var ntable = htmlEl("table", { id: "network-table" });
        row(ntable, ["this step", "sent", "lost", "delivered"]);
        ["pictures", "background"].forEach(function (kind) {
          var k = nrec[kind];
          row(ntable, [kind, String(k.sent), String(k.lost), String(k.delivered)], "net-" + kind);
        });
        netBox.appendChild(ntable);
        var qs = Object.keys(nrec.queues).map(function (n) { return n + " " + nrec.queues[n]; });
        netBox.appendChild(htmlEl("div", { id: "network-queues", "data-count": qs.length },
          "queues: " + (qs.length ? qs.join(", ") : "all empty")));
      }
    }

    var events = document.getElementById("step-events");
    events.textContent = "";
    logEntries.forEach(function (entry) {
      if (entry.step <= s && s <= entry.last) { events.appendChild(entry.render()); }
    });

    var now = null;
    Array.prototype.forEach.call(document.querySelectorAll("#log li"), function (li) {
      var t = Number(li.getAttribute("data-step"));
      var l = Number(li.getAttribute("data-last"));
      li.className = t > s ? "future" : (l >= s ? "now" : "past");
      if (t <= s) { now = li; }
    });
    var log = document.getElementById("log");
    if (now) { log.scrollTop = Math.max(0, now.offsetTop - log.offsetTop - log.clientHeight + now.offsetHeight + 4); }
  }

  /* The log: the story of the simulation as uavdsl simulate tells it (uavdsl/runtime/story.py
     computes the lines; the page only shows them). One entry per line, in step order; a folded
     run of quiet steps belongs to its first step. */
  var logEntries = (data.story || []).map(function (line) { return entry(line); });

  function entry(line) {
    return {
      step: line.step,
      last: line.last,
      render: function () {
        var li = htmlEl("li", {
          "data-step": line.step, "data-last": line.last, "data-who": line.who, "data-kind": line.kind
        });
        var heading = line.kind === "step" || line.kind === "quiet";
        var steps = line.last > line.step ? "steps " + line.step + "-" + line.last : "step " + line.step;
        li.appendChild(htmlEl("span", { "class": "step" }, heading ? steps + ": " : ""));
        li.appendChild(htmlEl("span", { "class": heading ? "where" : "text" }, line.text));
        return li;
      }
    };
  }

  function drawSummary() {
    var box = document.getElementById("summary");
    var sum = trace.summary;
    if (!sum) { box.textContent = "the trace has no summary (the simulation did not finish)"; return; }
    var text = sum.success ? "success: length " + sum.length + ", total staleness " + sum.staleness
      : "the mission failed";
    box.appendChild(htmlEl("div", { id: "outcome", "data-success": String(!!sum.success) }, text));
    var table = htmlEl("table");
    row(table, ["target", "taken", "received", "staleness"]);
    Object.keys(sum.targets || {}).forEach(function (t) {
      var m = sum.targets[t];
      row(table, [t, orDash(m.taken), orDash(m.received), orDash(m.staleness)]);
    });
    box.appendChild(table);
  }

  function show(s) {
    s = Math.max(0, Math.min(last, Math.floor(Number(s)) || 0));
    current = s;
    drawMap(s);
    drawPanel(s);
    slider.value = String(s);
    label.textContent = "step " + s;
    document.body.dataset.step = String(s);
    try {
      history.replaceState(null, "", "#step=" + s);
    } catch (ignored) {
      /* Some browsers refuse replaceState on file: URLs; the fragment is only a convenience. */
    }
  }

  function pause() {
    if (timer !== null) { clearInterval(timer); timer = null; }
    playButton.textContent = "\u25B6";
    playButton.setAttribute("aria-label", "play");
    document.body.dataset.playing = "false";
  }

  function play() {
    pause();
    if (current >= last) { show(0); }
    timer = setInterval(function () {
      if (current >= last) { pause(); } else { show(current + 1); }
    }, Number(speed.value));
    playButton.textContent = "||";
    playButton.setAttribute("aria-label", "pause");
    document.body.dataset.playing = "true";
  }

  function toggle() { if (timer === null) { play(); } else { pause(); } }

  function onKey(e) {
    var k = e.key;
    if (k === "ArrowRight") { pause(); show(current + 1); } else if (k === "ArrowLeft") { pause(); show(current - 1); } else if (k === "Home") { pause(); show(0); } else if (k === "End") { pause(); show(last); } else if (k === " " || k === "Spacebar") { toggle(); } else { return; }
    if (e.preventDefault && e.target === document.body) { e.preventDefault(); }
  }

  function fragment() {
    var out = {};
    location.hash.replace(/^#/, "").split("&").forEach(function (part) {
      var i = part.indexOf("=");
      if (i > 0) { out[decodeURIComponent(part.slice(0, i))] = decodeURIComponent(part.slice(i + 1)); }
    });
    return out;
  }

  function followFragment() {
    var f = fragment();
    if (f.step !== undefined && Number(f.step) !== current) { show(f.step); }
    return f;
  }

  document.getElementById("first").addEventListener("click", function () { pause(); show(0); });
  document.getElementById("prev").addEventListener("click", function () { pause(); show(current - 1); });
  document.getElementById("next").addEventListener("click", function () { pause(); show(current + 1); });
  document.getElementById("last").addEventListener("click", function () { pause(); show(last); });
  playButton.addEventListener("click", toggle);
  slider.addEventListener("input", function () { pause(); show(slider.value); });
  speed.addEventListener("change", function () { if (timer !== null) { play(); } });
  document.addEventListener("keydown", onKey);
  window.addEventListener("hashchange", followFragment);

  var logList = document.getElementById("log");
  logEntries.forEach(function (e) { logList.appendChild(e.render()); });
  drawSummary();
  var initial = fragment();
  show(initial.step !== undefined ? initial.step : 0);
  (initial.keys ? initial.keys.split(",") : []).forEach(function (key) {
    document.dispatchEvent(new KeyboardEvent("keydown", { key: key, bubbles: true }));
  });
  if (initial.play === "1") { play(); }
  document.body.dataset.ready = "true";
})();
