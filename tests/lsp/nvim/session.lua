-- Headless Neovim session: attach the built-in LSP client to `rapidlint lsp`, open a module of the fixture task,
-- wait for the diagnostics, ask for a hover, and write what Neovim received as JSON (read by test_neovim.py).
local out_path = os.getenv("RAPIDLINT_NVIM_OUT")
local root = os.getenv("RAPIDLINT_ROOT")
local cmd = vim.fn.json_decode(os.getenv("RAPIDLINT_CMD"))
local log_level = os.getenv("RAPIDLINT_NVIM_LOG")
if log_level then
  vim.lsp.set_log_level(log_level)
end

vim.cmd("edit " .. vim.fn.fnameescape(root .. "/MainModule.mod"))
local bufnr = vim.api.nvim_get_current_buf()
vim.api.nvim_buf_set_option(bufnr, "filetype", "rapid")

local client_id = vim.lsp.start_client({
  name = "rapidlint",
  cmd = cmd,
  root_dir = root,
  workspace_folders = { { uri = vim.uri_from_fname(root), name = "task" } },
  init_options = { debounce = 0 },
})
vim.lsp.buf_attach_client(bufnr, client_id)

local function has_code(code)
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    local lsp_d = d.user_data and d.user_data.lsp or {}
    if (d.code or lsp_d.code) == code then
      return true
    end
  end
  return false
end

local got = vim.wait(60000, function() return has_code("RL204") end, 50)

local diagnostics = {}
for _, d in ipairs(vim.diagnostic.get(bufnr)) do
  local lsp_d = d.user_data and d.user_data.lsp or {}
  table.insert(diagnostics, {
    lnum = d.lnum, col = d.col, end_lnum = d.end_lnum, end_col = d.end_col,
    severity = d.severity, code = d.code or lsp_d.code, source = d.source or lsp_d.source, message = d.message,
  })
end

local hover = vim.NIL
local params = { textDocument = { uri = vim.uri_from_bufnr(bufnr) }, position = { line = 7, character = 6 } }
local responses = vim.lsp.buf_request_sync(bufnr, "textDocument/hover", params, 20000)
for _, r in pairs(responses or {}) do
  if r.result and r.result.contents then
    hover = r.result.contents.value or r.result.contents
  end
end

local f = assert(io.open(out_path, "w"))
f:write(vim.fn.json_encode({ received = got, diagnostics = diagnostics, hover = hover,
                             log = vim.lsp.get_log_path() }))
f:close()
vim.lsp.stop_client(client_id)
vim.wait(2000, function() return vim.lsp.get_client_by_id(client_id) == nil end, 50)
vim.cmd("qall!")
