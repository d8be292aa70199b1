// The English catalog in force for the page's pure modules, as the page sets it before they
// run (web/lib/i18n.js). Imported first by the unit tests whose modules write messages.
import { readFileSync } from 'node:fs';
import { setCatalog } from '../../../web/lib/messages.js';

setCatalog(JSON.parse(readFileSync(new URL('../../../web/i18n/en.json', import.meta.url), 'utf8')));
