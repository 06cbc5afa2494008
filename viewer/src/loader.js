// The three ways a trajectory reaches the page: the file picker, a drop on the
// window, and ?file=URL (what `springbok view` uses). Each hands the whole file
// to `open(bytes, name)`.

function baseName(path) {
  return decodeURIComponent(path.split(/[?#]/)[0].split("/").pop() || path);
}

export async function fetchTrajectory(url) {
  const response = await fetch(url, { cache: "no-store" });
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

/**
 * @param {(bytes: Uint8Array, name: string) => Promise<void>} open
 * @param {(error: Error) => void} fail
 */
export function installLoaders(open, fail) {
  const input = document.getElementById("file-input");
  const pick = () => input.click();
  document.getElementById("open").addEventListener("click", pick);
  document.getElementById("open-welcome").addEventListener("click", pick);

  const openFile = async (file) => {
    try {
      await open(new Uint8Array(await file.arrayBuffer()), file.name);
    } catch (e) {
      fail(e);
    }
  };
  input.addEventListener("change", () => {
    if (input.files.length) openFile(input.files[0]);
    input.value = ""; // picking the same file again reloads it
  });

  // dragenter/dragleave fire for every child element; count them
  let depth = 0;
  const hasFiles = (e) => [...(e.dataTransfer?.types || [])].includes("Files");
  window.addEventListener("dragenter", (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (depth++ === 0) document.body.classList.add("dragging");
  });
  window.addEventListener("dragleave", () => {
    if (depth > 0 && --depth === 0) document.body.classList.remove("dragging");
  });
  window.addEventListener("dragover", (e) => {
    if (hasFiles(e)) e.preventDefault();
  });
  window.addEventListener("drop", (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth = 0;
    document.body.classList.remove("dragging");
    if (e.dataTransfer.files.length) openFile(e.dataTransfer.files[0]);
  });

  const url = new URLSearchParams(location.search).get("file");
  if (url) {
    return fetchTrajectory(url).then((bytes) => open(bytes, baseName(url)), fail);
  }
  return Promise.resolve();
}
