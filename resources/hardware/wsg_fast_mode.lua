-- Handover Studio: the WSG gripper's side of the paper's fast mode (drivers/wsg/wsg_gripper.hpp).
-- The host closes the grip-force loop at 50 Hz and sends a finger speed; this script applies it
-- and answers with the state the host needs, in one exchange:
--   0xB0  read       request: no payload
--                    reply:   status, system state (uint32), width (float mm), speed (float mm/s),
--                             grasping force (float N)
--   0xB2  set speed  request: finger speed (float mm/s, + opens, − closes)
--                    reply:   as 0xB0
-- Floats are little-endian IEEE-754 single precision, as everywhere in the WSG protocol.
-- Safety: when no 0xB2 arrives for HOST_TIMEOUT_MS the fingers stop where they are (the object
-- stays held; the script never opens on its own); non-finite or out-of-range speeds are refused
-- with E_INVALID_PARAMETER and stop the fingers.
-- Install: resources/hardware/README.md.

local READ = 0xB0
local SET_SPEED = 0xB2
local HOST_TIMEOUT_MS = 200
local MAX_SPEED = 420  -- mm/s, the WSG-50's; a WSG-32's is lower (the host's profile limits it)

cmd.register(READ)
cmd.register(SET_SPEED)

local speedMode = false
-- Idle milliseconds since the last speed command, counted in 1 ms sleeps (no clock API needed;
-- a late count only makes the hold later by the time the script spent handling commands).
local idleMs = 0

local function state_reply(id, status)
  cmd.send(id, etob(status), ntob(gripper.state()), ntob(mc.position()), ntob(mc.speed()),
           ntob(mc.aforce()))
end

local function bytes_to_float(payload)
  if payload == nil or #payload ~= 4 then return nil end
  return bton({payload[1], payload[2], payload[3], payload[4]})
end

local function hold()
  if speedMode then
    mc.stop()
    speedMode = false
  end
end

local function handle(id, payload)
  if id == READ then
    state_reply(id, E_SUCCESS)
  elseif id == SET_SPEED then
    local speed = bytes_to_float(payload)
    if speed == nil or speed ~= speed or math.abs(speed) > MAX_SPEED then
      hold()
      state_reply(id, E_INVALID_PARAMETER)
      return
    end
    if speed == 0 then
      hold()
    else
      mc.speed(speed)
      speedMode = true
    end
    idleMs = 0
    state_reply(id, E_SUCCESS)
  end
end

while true do
  if cmd.online() then
    if cmd.available() > 0 then
      local ok, problem = pcall(function() handle(cmd.read()) end)
      if not ok then
        printf("wsg_fast_mode: %s\n", tostring(problem))
        hold()
      end
    elseif speedMode and idleMs > HOST_TIMEOUT_MS then
      hold()  -- the host fell silent: keep the grip, stop moving
    else
      sleep(1)
      idleMs = idleMs + 1
    end
  else
    hold()
    sleep(50)
  end
end
