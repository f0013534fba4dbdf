// Injected at the top of a copy of a report page by tests/browser.rs. It records console
// errors and uncaught errors, and after load measures every table and chart, then writes the
// measurements as JSON into <pre id="hotadvisor-browser-check"> for `chromium --dump-dom`.
(function () {
  "use strict";
  var errors = [];
  var originalError = console.error;
  console.error = function () {
    errors.push("console.error: " + Array.prototype.map.call(arguments, String).join(" "));
    return originalError.apply(console, arguments);
  };
  window.addEventListener("error", function (e) {
    var what = e.message || (e.target && (e.target.src || e.target.href)) || e.type;
    errors.push("error: " + what);
  }, true);
  window.addEventListener("unhandledrejection", function (e) {
    errors.push("unhandled rejection: " + String(e.reason));
  });

  // "r,g,b" of a colour that is not a grey (nor white/black), else null.
  function chromatic(colour) {
    var m = /rgba?\(([\d.]+),\s*([\d.]+),\s*([\d.]+)(?:,\s*([\d.]+))?\)/.exec(colour || "");
    if (!m || (m[4] !== undefined && Number(m[4]) === 0)) return null;
    var r = Number(m[1]), g = Number(m[2]), b = Number(m[3]);
    return Math.max(r, g, b) - Math.min(r, g, b) > 24 ? r + "," + g + "," + b : null;
  }

  // Series colours the chart's <desc> lists (`colour=#1F77B4`), as "r,g,b".
  function seriesColours(svg) {
    var desc = svg.querySelector("desc");
    var found = [];
    var re = /colour=#([0-9a-fA-F]{6})/g, m;
    var lines = desc ? desc.textContent.split("\n") : [];
    lines.forEach(function (line) {
      if (!/^series /.test(line)) return;
      while ((m = re.exec(line)) !== null) {
        var n = parseInt(m[1], 16);
        found.push(((n >> 16) & 255) + "," + ((n >> 8) & 255) + "," + (n & 255));
      }
      re.lastIndex = 0;
    });
    return found;
  }

  function chart(svg) {
    var box = svg.getBoundingClientRect();
    var groups = {};
    var shapes = svg.querySelectorAll("polyline, path, polygon, line, rect, circle, ellipse");
    Array.prototype.forEach.call(shapes, function (el) {
      var r = el.getBoundingClientRect();
      if (r.width <= 0 && r.height <= 0) return;
      var cs = getComputedStyle(el);
      if (cs.display === "none" || cs.visibility === "hidden" || Number(cs.opacity) === 0) return;
      [cs.fill !== "none" ? chromatic(cs.fill) : null,
       cs.stroke !== "none" ? chromatic(cs.stroke) : null].forEach(function (c) {
        if (!c) return;
        var g = groups[c] || (groups[c] = { marks: 0, max_width: 0, max_height: 0 });
        g.marks += 1;
        g.max_width = Math.max(g.max_width, r.width);
        g.max_height = Math.max(g.max_height, r.height);
      });
    });
    // A colour is drawn data when it is more than one legend swatch (at most 24 x 14 px).
    var drawn = Object.keys(groups).filter(function (c) {
      var g = groups[c];
      return g.marks >= 2 || g.max_width > 24 || g.max_height > 14;
    });
    var series = seriesColours(svg);
    var drawnSeries = series.filter(function (c) { return drawn.indexOf(c) >= 0; });
    var title = svg.querySelector("title");
    var caption = svg.closest("figure") && svg.closest("figure").querySelector("figcaption");
    return {
      title: (title && title.textContent.trim()) || (caption && caption.textContent.trim()) || "(untitled)",
      width_px: box.width,
      height_px: box.height,
      no_data_label: Array.prototype.some.call(svg.querySelectorAll("text"), function (t) {
        return t.textContent.trim() === "no data";
      }),
      series_listed: series.length,
      series_drawn: drawnSeries.length,
      colours_drawn: drawn.length
    };
  }

  window.addEventListener("load", function () {
    var main = document.querySelector("main");
    // What a reader sees before opening anything: the page's height and its rendered text
    // with every <details> closed, and the first screen's text. Then every block is opened
    // so the tables and charts behind them are measured too.
    var closedHeight = document.documentElement.scrollHeight;
    var visibleText = (main || document.body).innerText;
    var first = document.querySelector("section.first-screen");
    var firstText = first ? first.innerText : null;
    Array.prototype.forEach.call(document.querySelectorAll("details"), function (d) {
      d.open = true;
    });
    var mainBox = main ? main.getBoundingClientRect() : document.body.getBoundingClientRect();
    var padRight = main ? parseFloat(getComputedStyle(main).paddingRight) : 0;
    var tables = Array.prototype.map.call(document.querySelectorAll("table"), function (t) {
      var r = t.getBoundingClientRect();
      var head = t.querySelector("th");
      return { first_header: head ? head.textContent.trim() : "", left_px: r.left, right_px: r.right, width_px: r.width };
    });
    var svgs = Array.prototype.filter.call(document.querySelectorAll("svg"), function (s) {
      return !s.parentElement.closest("svg");
    });
    var out = {
      window_px: window.innerWidth,
      viewport_px: document.documentElement.clientWidth,
      content_right_px: mainBox.right - padRight,
      page_width_px: document.documentElement.scrollWidth,
      page_height_px: closedHeight,
      page_height_open_px: document.documentElement.scrollHeight,
      visible_text: visibleText,
      first_screen_text: firstText,
      print_rules: Array.prototype.some.call(document.styleSheets, function (sheet) {
        return Array.prototype.some.call(sheet.cssRules, function (rule) {
          return rule.media && /print/.test(rule.media.mediaText);
        });
      }),
      tables: tables,
      charts: svgs.map(chart),
      errors: errors
    };
    var pre = document.createElement("pre");
    pre.id = "hotadvisor-browser-check";
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  });
})();
