def d_lost_visitor_with_map():
    """A happy sound at once, then lie down (wrong: they are still far away, and it ignores them when they stop)."""
    play_sound(sound="happy")
    lie_down(speed_scale=0.6)
    wait(seconds=5.0)
