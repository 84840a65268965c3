// Reads every message of a cmcl run's bag with readers cmcl did not write: the MCAP project's
// indexed reader (@mcap/core) and Foxglove's ROS 2 CDR deserializer, and checks them against the
// run's own outputs: TUM trajectories, exchanges.csv, scenario.yaml and metadata.yaml.
//
// usage: node --test read_bag.test.mjs   with CMCL_RUN_DIRS set to run folders, separated by ':'

import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import test from "node:test";

const dirs = (process.env.CMCL_RUN_DIRS ?? "").split(":").filter((d) => d.length > 0);
if (dirs.length === 0) throw new Error("set CMCL_RUN_DIRS to run folders written with cmcl run --bag");

// Foxglove's deserializer reads builtin_interfaces/Time as { sec, nsec }.
const ns = (t) => BigInt(t.sec) * 1000000000n + BigInt(t.nsec ?? t.nanosec);
const yaw = (q) => Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
const angleDiff = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

function readTum(file) {
  return fs
    .readFileSync(file, "utf8")
    .trim()
    .split("\n")
    .map((line) => line.split(" ").map(Number));
}

function readCsv(file) {
  const [header, ...rows] = fs.readFileSync(file, "utf8").trim().split("\n");
  const names = header.split(",");
  return rows.map((row) => Object.fromEntries(row.split(",").map((v, i) => [names[i], v])));
}

/** Every message of the bag, decoded, by topic; and the reader. */
async function readBag(file) {
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) },
  });
  const decoders = new Map();
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    assert.equal(schema.encoding, "ros2msg", channel.topic);
    assert.equal(channel.messageEncoding, "cdr", channel.topic);
    decoders.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  const byTopic = new Map();
  for await (const m of reader.readMessages()) {
    const topic = reader.channelsById.get(m.channelId).topic;
    if (!byTopic.has(topic)) byTopic.set(topic, []);
    byTopic.get(topic).push({ logTime: m.logTime, message: decoders.get(m.channelId).readMessage(m.data) });
  }
  return { reader, byTopic };
}

for (const dir of dirs) {
  test(`the bag of ${path.basename(dir)}`, async (t) => {
    const { reader, byTopic } = await readBag(path.join(dir, "run.mcap"));
    const scenario = fs.readFileSync(path.join(dir, "scenario.yaml"), "utf8");
    const robots = [...scenario.matchAll(/^  - name: (\S+)$/gm)].map((m) => m[1]);
    assert.ok(robots.length >= 2, "the scenario's robots");

    await t.test("the summary indexes every chunk and counts every message", () => {
      assert.ok(reader.chunkIndexes.length > 0);
      for (const chunk of reader.chunkIndexes) {
        assert.equal(chunk.compression, "zstd");
        assert.ok(chunk.messageIndexOffsets.size > 0);
      }
      let total = 0n;
      for (const [id, count] of reader.statistics.channelMessageCounts) {
        const topic = reader.channelsById.get(id).topic;
        assert.equal(BigInt(byTopic.get(topic)?.length ?? 0), count, topic);
        total += count;
      }
      assert.equal(reader.statistics.messageCount, total);
      const metadata = fs.readFileSync(path.join(dir, "metadata.yaml"), "utf8");
      for (const [topic, messages] of byTopic) {
        const entry = new RegExp(`name: ${topic}\\n[\\s\\S]*?\\n      message_count: (\\d+)`).exec(metadata);
        assert.ok(entry, `${topic} in metadata.yaml`);
        assert.equal(Number(entry[1]), messages.length, topic);
      }
    });

    await t.test("the run's scenario travels in the metadata", async () => {
      const records = [];
      for await (const m of reader.readMetadata({ name: "cmcl_run" })) records.push(m);
      assert.equal(records.length, 1);
      assert.ok(records[0].metadata.get("scenario").includes("format: cmcl-scenario"));
    });

    await t.test("one map, its cells as the header says", () => {
      const [map] = byTopic.get("/map");
      assert.equal(byTopic.get("/map").length, 1);
      assert.equal(map.message.data.length, map.message.info.width * map.message.info.height);
      assert.equal(map.message.header.frame_id, "map");
    });

    for (const robot of robots) {
      await t.test(`${robot}: ground truth at every TUM sample`, () => {
        const truth = new Map(byTopic.get(`/${robot}/ground_truth`).map((m) => [ns(m.message.header.stamp), m.message.pose]));
        for (const [time, x, y, , qx, qy, qz, qw] of readTum(path.join(dir, `${robot}_gt.tum`))) {
          const pose = truth.get(BigInt(Math.round(time * 1e9)));
          assert.ok(pose, `${robot} ground truth at ${time} s`);
          assert.ok(Math.abs(pose.position.x - x) < 1e-6 && Math.abs(pose.position.y - y) < 1e-6, `${robot} at ${time} s`);
          assert.ok(angleDiff(yaw(pose.orientation), yaw({ x: qx, y: qy, z: qz, w: qw })) < 1e-6);
        }
      });

      await t.test(`${robot}: one pose per TUM estimate, same stamps and poses`, () => {
        const poses = byTopic.get(`/${robot}/pose`);
        const rows = readTum(path.join(dir, `${robot}_est.tum`));
        assert.equal(poses.length, rows.length);
        rows.forEach(([time, x, y, , qx, qy, qz, qw], k) => {
          const { header, pose } = poses[k].message;
          assert.equal(ns(header.stamp), BigInt(Math.round(time * 1e9)));
          assert.ok(Math.abs(pose.pose.position.x - x) < 1e-6 && Math.abs(pose.pose.position.y - y) < 1e-6);
          assert.ok(angleDiff(yaw(pose.pose.orientation), yaw({ x: qx, y: qy, z: qz, w: qw })) < 1e-6);
        });
      });

      await t.test(`${robot}: scans, odometry and transforms`, () => {
        const scans = byTopic.get(`/${robot}/scan`);
        const beams = Number(/lidar: \{beams: (\d+)/.exec(scenario.slice(scenario.indexOf(`name: ${robot}`)))[1]);
        assert.ok(scans.length > 0);
        for (const { logTime, message } of scans) {
          assert.equal(message.ranges.length, beams);
          assert.equal(ns(message.header.stamp), logTime);
          assert.equal(message.header.frame_id, `${robot}/base_link`);
        }
        const odom = byTopic.get(`/${robot}/odom`);
        assert.equal(odom.length, byTopic.get(`/${robot}/ground_truth`).length);
        assert.equal(odom[0].message.child_frame_id, `${robot}/base_link`);
      });
    }

    await t.test("every step's transforms name the REP 105 frames", () => {
      const tf = byTopic.get("/tf");
      assert.equal(tf.length, byTopic.get(`/${robots[0]}/odom`).length);
      const pairs = (topic) => new Set(byTopic.get(topic).flatMap((m) => m.message.transforms.map((x) => `${x.header.frame_id}>${x.child_frame_id}`)));
      const frames = pairs("/tf"), estimated = pairs("/cmcl/tf");
      assert.equal(byTopic.get("/cmcl/tf").length, byTopic.get(`/${robots[0]}/pose`).length);
      for (const robot of robots) {
        assert.ok(frames.has(`${robot}/odom>${robot}/base_link`));
        assert.ok(estimated.has(`map>${robot}/odom`));
      }
    });

    await t.test("the Foxglove layout shows topics the bag has", { skip: robots.join() !== "A,B" && "its robots are not A and B" }, () => {
      const layout = JSON.parse(fs.readFileSync(new URL("../../../docs/foxglove-layout.json", import.meta.url), "utf8"));
      const named = [];
      for (const config of Object.values(layout.configById)) {
        named.push(...Object.keys(config.topics ?? {}));
        named.push(...(config.paths ?? []).map((p) => p.value.slice(0, p.value.indexOf("."))));
        if (config.topicPath) named.push(config.topicPath);
      }
      assert.ok(named.length >= 10);
      for (const topic of named) assert.ok(byTopic.has(topic), `${topic} of docs/foxglove-layout.json`);
    });

    await t.test("one exchange message per row of exchanges.csv", () => {
      const rows = readCsv(path.join(dir, "exchanges.csv"));
      const sent = byTopic.get("/exchange") ?? [];
      assert.equal(sent.length, rows.length);
      rows.forEach((row, k) => {
        const m = sent[k].message;
        assert.equal(m.sender, row.sender);
        assert.equal(m.receiver, row.receiver);
        assert.equal(m.method, row.method);
        assert.equal(m.fate, row.fate);
        assert.equal(m.data.length, Number(row.bytes));
        assert.ok(Math.abs(Number(ns(m.header.stamp)) / 1e9 - Number(row.time_s)) < 1e-3);
        assert.equal(m.points.length, m.weights.length);
        assert.ok(m.points.length > 0);
      });
    });
  });
}
