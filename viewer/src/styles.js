// The pages' CSS, bundled into the script (a replay file is one HTML file).
import uplotCss from 'uplot/dist/uPlot.min.css';
import viewerCss from './style.css';

export function injectStyles() {
  const style = document.createElement('style');
  style.textContent = uplotCss + viewerCss;
  document.head.appendChild(style);
}
