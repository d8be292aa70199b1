// @ts-check
// The languages the page offers, each named in itself (pure: node's tests import it).
// Adding a language is its catalog, web/i18n/<code>.json, and one line here.

export const LANGUAGES = /** @type {const} */ ({
  en: 'English',
  ja: '日本語',
});

/** @param {string} lang @returns {lang is keyof typeof LANGUAGES} */
export function isLanguage(lang) { return Object.hasOwn(LANGUAGES, lang); }
