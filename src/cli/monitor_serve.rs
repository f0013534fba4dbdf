//! `monitor --serve ADDR`: the monitor's page served live. `GET /` is the page with a script
//! that listens to `GET /events`, a server-sent-event stream: each event's data is the page's
//! live part (state, plan update, alarms, charts, readings) as a JSON string, pushed when the
//! monitor has new rows, at most every `MIN_PUSH` s. Requests are taken between the monitor's
//! steps, never blocking it; a client whose connection breaks is dropped and the monitor goes
//! on.

use hotadvisor::monitor::Monitor;
use hotadvisor::scenario::Scenario;
use std::io::Write;
use std::time::{Duration, Instant};

/// Shortest time between two pushes (s).
const MIN_PUSH: f64 = 0.5;

/// The live page's server and its event-stream clients.
pub struct LiveServer {
    server: tiny_http::Server,
    clients: Vec<Box<dyn Write + Send>>,
    /// Rows and plan updates at the last push (a plan update from the worker is news too).
    pushed_rows: Option<(usize, usize)>,
    last_push: Instant,
    /// The address served, for messages.
    pub address: String,
}

impl LiveServer {
    /// Listens on `address`; a port in use or a bad address is the error text.
    pub fn bind(address: &str) -> Result<LiveServer, String> {
        let server = tiny_http::Server::http(address).map_err(|e| e.to_string())?;
        Ok(LiveServer {
            server,
            clients: Vec::new(),
            pushed_rows: None,
            last_push: Instant::now(),
            address: address.to_string(),
        })
    }

    /// Answers the requests waiting, then pushes the live part when the monitor has new rows
    /// (or `force`).
    pub fn tick(&mut self, m: &Monitor, force: bool) {
        let scenario = m.scenario();
        while let Ok(Some(request)) = self.server.try_recv() {
            let path = request.url().split('?').next().unwrap_or("").to_string();
            match path.as_str() {
                "/" | "/index.html" | "/monitor.html" => {
                    let html = hotadvisor::pages::monitor::monitor_html(scenario, m, true);
                    let header =
                        tiny_http::Header::from_bytes("Content-Type", "text/html; charset=utf-8")
                            .expect("a valid header");
                    let _ =
                        request.respond(tiny_http::Response::from_data(html).with_header(header));
                }
                "/events" => {
                    let mut writer = request.into_writer();
                    let head = "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-cache\r\nConnection: keep-alive\r\n\r\n";
                    let first = event(scenario, m);
                    if writer
                        .write_all(head.as_bytes())
                        .and_then(|()| writer.write_all(first.as_bytes()))
                        .and_then(|()| writer.flush())
                        .is_ok()
                    {
                        self.clients.push(writer);
                    }
                }
                _ => {
                    let _ = request.respond(
                        tiny_http::Response::from_string("not found").with_status_code(404),
                    );
                }
            }
        }
        let now = (m.log.len(), m.plan_updates.len());
        let changed = self.pushed_rows != Some(now);
        let due = self.last_push.elapsed() >= Duration::from_secs_f64(MIN_PUSH);
        if (changed || force) && due && !self.clients.is_empty() {
            let text = event(scenario, m);
            self.clients.retain_mut(|c| {
                c.write_all(text.as_bytes())
                    .and_then(|()| c.flush())
                    .is_ok()
            });
            self.pushed_rows = Some(now);
            self.last_push = Instant::now();
        }
    }
}

/// One server-sent event carrying the live part as a JSON string (one `data:` line).
fn event(scenario: &Scenario, m: &Monitor) -> String {
    let live = hotadvisor::pages::monitor::live_html(scenario, m);
    format!("data: {}\n\n", serde_json::Value::String(live))
}
