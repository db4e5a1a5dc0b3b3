-- wrk script for bench/load_test.sh: every request POSTs the same image to
-- /api/digitize as multipart/form-data; at the end one summary line with the
-- request count, errors, latency percentiles and requests per second.
local image_path = os.getenv("LOAD_TEST_IMAGE")
local f = assert(io.open(image_path, "rb"), "cannot read " .. tostring(image_path))
local image = f:read("*a")
f:close()

local boundary = "satinflowloadtest7d1f0c"
wrk.method = "POST"
wrk.path = "/api/digitize"
wrk.headers["Content-Type"] = "multipart/form-data; boundary=" .. boundary
wrk.body = "--" .. boundary .. "\r\n" ..
    "Content-Disposition: form-data; name=\"file\"; filename=\"shape.png\"\r\n" ..
    "Content-Type: image/png\r\n\r\n" .. image .. "\r\n" ..
    "--" .. boundary .. "\r\n" ..
    "Content-Disposition: form-data; name=\"width_mm\"\r\n\r\n40\r\n" ..
    "--" .. boundary .. "--\r\n"

function done(summary, latency, requests)
    local e = summary.errors
    local seconds = summary.duration / 1e6
    io.write(string.format(
        "load_test: requests %d in %.1f s; %.1f requests/s; errors: connect %d, read %d, write %d, timeout %d, " ..
        "non-2xx %d; latency p50 %.1f ms, p90 %.1f ms, p99 %.1f ms, max %.1f ms\n",
        summary.requests, seconds, summary.requests / seconds, e.connect, e.read, e.write, e.timeout, e.status,
        latency:percentile(50) / 1000, latency:percentile(90) / 1000, latency:percentile(99) / 1000,
        latency.max / 1000))
end
