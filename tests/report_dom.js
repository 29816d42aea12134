// A minimal DOM that runs the report page's script on its data (tests/test_report_summary.py): node report_dom.js PAGE
// prints how many elements of each tag the script made.
const fs = require('fs');
const html = fs.readFileSync(process.argv[2], 'utf8');
const data = html.match(/<script id="data" type="application\/json">([\s\S]*?)<\/script>/)[1];
const script = html.match(/<script>\n([\s\S]*?)<\/script>/)[1];
const counts = {};
class El {
  constructor(tag) { this.tag = tag; this.children = []; this.attrs = {}; this.style = {}; this.dataset = {}; this._text = '';
    this.classList = {add() {}, remove() {}}; counts[tag] = (counts[tag] || 0) + 1; }
  setAttribute(k, v) { this.attrs[k] = String(v); }
  appendChild(c) { this.children.push(c); return c; }
  addEventListener() {}
  dispatchEvent() {}
  set textContent(t) { this._text = String(t); } get textContent() { return this._text; }
  set innerHTML(t) { this.children = []; }
}
const byId = {data: Object.assign(new El('script'), {_text: data})};
const document = {
  getElementById(id) { return byId[id] || (byId[id] = new El('div')); },
  querySelector(sel) { return byId[sel] || (byId[sel] = new El('tbody')); },
  querySelectorAll() { return []; },
  createElement(tag) { return new El(tag); },
  createElementNS(ns, tag) { return new El(tag); },
  createDocumentFragment() { return new El('fragment'); },
  createTextNode(t) { return new El('text'); },
  body: {dataset: {}},
};
const location = {hash: ''};
new Function('document', 'location', script)(document, location);
console.log(JSON.stringify(counts));
