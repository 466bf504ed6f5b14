def b_sneeze_response(back: float = 1.0):
    """Turn away from the sneeze and back off, saying nothing (wrong: it ignores the person)."""
    p = wait_for_person(max_distance=1.8, timeout=15.0)
    rotate(angle=3.1416, speed=1.2)
    move_forward(distance=back, speed=0.4)
