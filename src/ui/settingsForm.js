// Two-way binding between the rendering controls and the settings object.
import { ORDER_RANGE } from './bundled.js';

/**
 * @typedef {object} UiSettings
 * @property {'3D'|'2D'|'mixed'} type
 * @property {number} order
 * @property {0|1|2} imageOrder
 * @property {boolean} nfc
 * @property {'vls'|'magls'} decoder
 * @property {boolean} maxRE
 */

/**
 * Clamps an order into the type's range.
 * @param {UiSettings['type']} type
 * @param {number} order
 */
export function clampOrder(type, order) {
  const [lo, hi] = ORDER_RANGE[type];
  return Math.min(hi, Math.max(lo, Math.round(Number.isFinite(order) ? order : lo)));
}

/**
 * @param {Document} doc
 * @param {UiSettings} initial
 * @param {(s: UiSettings) => void} onChange
 */
export function bindSettingsForm(doc, initial, onChange) {
  const $ = (id) => /** @type {HTMLSelectElement & HTMLInputElement} */ (doc.getElementById(id));
  const type = $('type-select');
  const order = $('order-select');
  const images = $('images-select');
  const decoder = $('decoder-select');
  const nfc = $('nfc-check');
  const maxRE = $('maxre-check');

  const fillOrders = (t, selected) => {
    const [lo, hi] = ORDER_RANGE[t];
    order.replaceChildren();
    for (let n = lo; n <= hi; n++) {
      const o = doc.createElement('option');
      o.value = String(n);
      o.textContent = `N = ${n}`;
      order.append(o);
    }
    order.value = String(clampOrder(t, selected));
  };

  /** @returns {UiSettings} */
  const read = () => ({
    type: /** @type {UiSettings['type']} */ (type.value),
    order: Number(order.value),
    imageOrder: /** @type {0|1|2} */ (Number(images.value)),
    nfc: nfc.checked,
    decoder: /** @type {'vls'|'magls'} */ (decoder.value),
    maxRE: maxRE.checked,
  });

  /** @param {UiSettings} s */
  const write = (s) => {
    type.value = s.type;
    fillOrders(s.type, s.order);
    images.value = String(s.imageOrder);
    decoder.value = s.decoder;
    nfc.checked = s.nfc;
    maxRE.checked = s.maxRE;
  };

  write(initial);
  type.addEventListener('change', () => { fillOrders(/** @type {UiSettings['type']} */ (type.value), Number(order.value)); onChange(read()); });
  for (const el of [order, images, decoder, nfc, maxRE]) el.addEventListener('change', () => onChange(read()));
  return { read, write };
}
