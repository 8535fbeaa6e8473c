// marco-asp serve: what the page adds when scripts run. The page works without it
// (the form is a plain GET form; the server renders every result into the HTML).
// Here: pick the start by clicking a place on the map, show side B's settings only
// when comparing, grey out modules the chosen variant does not load, and leave
// default values out of the URL so that links stay short.
(function () {
  "use strict";
  const form = document.getElementById("form");
  const data = JSON.parse(document.getElementById("page-data").textContent);

  // -- the start: the place nearest to a click on a map ------------------------------
  function nearestPlace(svg, event) {
    const pt = svg.createSVGPoint();
    pt.x = event.clientX;
    pt.y = event.clientY;
    const at = pt.matrixTransform(svg.getScreenCTM().inverse());
    let best = null;
    let bestDist = Infinity;
    for (const dot of svg.querySelectorAll("circle[data-place]")) {
      const dx = dot.cx.baseVal.value - at.x;
      const dy = dot.cy.baseVal.value - at.y;
      const dist = dx * dx + dy * dy;
      if (dist < bestDist) {
        bestDist = dist;
        best = dot.getAttribute("data-place");
      }
    }
    return bestDist <= 40 * 40 ? best : null;
  }

  function startName(svg, place) {
    // a named position is given by its number, as on the command line
    const pos = svg.querySelector('g.position[data-place="' + place + '"] text');
    return pos ? pos.textContent.trim() : place;
  }

  for (const svg of document.querySelectorAll(".map svg")) {
    svg.classList.add("pickable");
    svg.addEventListener("click", function (event) {
      const place = nearestPlace(svg, event);
      if (place === null) return;
      document.getElementById("start").value = startName(svg, place);
      submit();
    });
  }

  // -- side B shown only when comparing ---------------------------------------------
  const compare = document.getElementById("compare");
  const sideB = document.getElementById("setting-b");
  function showB() {
    sideB.querySelector(".setting-body").hidden = !compare.checked;
  }
  compare.addEventListener("change", showB);
  showB();

  // -- modules the variant does not load ----------------------------------------------
  for (const select of document.querySelectorAll("select.variant")) {
    const box = select.closest("fieldset");
    const mark = function () {
      const loaded = data.variants[select.value] || [];
      for (const input of box.querySelectorAll("input[data-module]")) {
        const absent = loaded.indexOf(input.dataset.module) < 0;
        input.closest("label").classList.toggle("absent", absent);
        input.closest("label").title = absent
          ? "not in variant " + select.value : "asp/" + input.dataset.module + ".lp";
      }
    };
    select.addEventListener("change", mark);
    mark();
  }

  // -- short links: defaults and side B (when not comparing) stay out of the URL -------
  const defaults = { variant: "full", mode: "joint", b_variant: "full", b_mode: "joint" };
  function submit() {
    for (const el of form.elements) {
      if (!el.name) continue;
      const isB = el.name.startsWith("b_");
      if ((isB && !compare.checked) || defaults[el.name] === el.value ||
          (el.name === "start" && el.value === "") || (el.name === "text" && el.value === "")) {
        el.disabled = true;
      }
    }
    form.submit();
  }
  form.addEventListener("submit", function (event) {
    event.preventDefault();
    submit();
  });
  // coming back to the page (history) must find the fields enabled again
  window.addEventListener("pageshow", function () {
    for (const el of form.elements) el.disabled = false;
  });
})();
