"""The in-process channel: seeded loss, delay, jitter, reordering and duplication."""

from spqr.coordination import Channel, ChannelParams


def broadcast(channel, n, dt=0.01):
    got = []
    for i in range(n):
        channel.send("a", i.to_bytes(2, "big"), i * dt)
        got += channel.receive("b", i * dt)
    got += channel.receive("b", 1e6)
    return [int.from_bytes(p, "big") for p in got]


def test_without_impairments_every_packet_arrives_once_in_order():
    c = Channel()
    c.join("b")
    assert broadcast(c, 100) == list(range(100))


def test_loss_drops_about_the_configured_share_and_is_seeded():
    runs = []
    for _ in range(2):
        c = Channel(ChannelParams(loss=0.3), seed=4)
        c.join("b")
        runs.append(broadcast(c, 2000))
    assert runs[0] == runs[1]
    assert 0.27 < 1 - len(runs[0]) / 2000 < 0.33


def test_delay_holds_a_packet_until_its_time():
    c = Channel(ChannelParams(delay=0.1))
    c.join("b")
    c.send("a", b"x", 1.0)
    assert c.receive("b", 1.05) == []
    assert c.receive("b", 1.1) == [b"x"]


def test_reordering_and_jitter_deliver_out_of_order():
    c = Channel(ChannelParams(jitter=0.05, reorder=0.2), seed=1)
    c.join("b")
    got = broadcast(c, 300)
    assert sorted(got) == list(range(300)) and got != sorted(got)


def test_duplication_delivers_some_packets_twice():
    c = Channel(ChannelParams(duplicate=0.2), seed=2)
    c.join("b")
    got = broadcast(c, 500)
    assert set(got) == set(range(500)) and 60 < len(got) - 500 < 140


def test_a_down_robot_neither_sends_nor_hears():
    c = Channel()
    c.join("b")
    c.down.add("a")
    c.send("a", b"x", 0.0)
    assert c.receive("b", 1.0) == []


def test_the_sender_does_not_hear_itself():
    c = Channel()
    c.join("b")
    c.send("a", b"x", 0.0)
    assert c.receive("a", 1.0) == [] and c.receive("b", 1.0) == [b"x"]
