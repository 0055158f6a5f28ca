-- A spur gear with involute teeth, for a 3D printer: the outline is built in
-- 2D (one polygon, teeth flank by flank), the bore is cut with a 2D
-- difference, and the result is extruded.
--
--   versor scripts/examples/spur_gear.lua -o gear.stl -D teeth=32 -D module=1.5
--
-- Two gears mesh when they have the same module and pressure angle; their
-- centers are then module * (teeth1 + teeth2) / 2 apart.

local teeth = param("teeth", 20, "number of teeth")
local module = param("module", 2, "module in mm: pitch diameter / teeth")
local pressure_angle = param("pressure_angle", 20, "pressure angle in degrees")
local thickness = param("thickness", 6, "face width (height of the extrusion) in mm")
local bore = param("bore", 5, "diameter of the shaft hole in mm (0: none)")
local flank_points = param("flank_points", 8, "points on each involute flank")

local pitch_r = module * teeth / 2
local base_r = pitch_r * math.cos(math.rad(pressure_angle))
local tip_r = pitch_r + module           -- addendum: one module
local root_r = pitch_r - 1.25 * module   -- dedendum: 1.25 modules

-- The involute of the base circle, unrolled by t radians, is at radius
-- base_r * sqrt(1 + t^2) and polar angle t - atan(t).
local function involute_angle(t) return t - math.atan(t) end
local function t_at(r) return math.sqrt(math.max((r / base_r) ^ 2 - 1, 0)) end

-- Half the tooth's angular width at the pitch circle, plus the involute's
-- angle there: the flank at unroll t is at angle +-(half_base - inv(t)).
local alpha = math.rad(pressure_angle)
local half_base = math.pi / (2 * teeth) + (math.tan(alpha) - alpha)

local function polar(r, a) return {r * math.cos(a), r * math.sin(a)} end

local outline = {}
local function add(p) outline[#outline + 1] = p end
local t_lo, t_hi = t_at(math.max(root_r, base_r)), t_at(tip_r)
for i = 0, teeth - 1 do
  local c = 2 * math.pi * i / teeth
  add(polar(root_r, c - math.pi / teeth))  -- middle of the gap before this tooth
  -- Below the base circle (small gears) the flank is radial.
  if root_r < base_r then add(polar(root_r, c - half_base)) end
  for k = 0, flank_points do               -- rising flank
    local t = t_lo + (t_hi - t_lo) * k / flank_points
    add(polar(base_r * math.sqrt(1 + t * t), c - (half_base - involute_angle(t))))
  end
  for k = flank_points, 0, -1 do           -- falling flank, mirrored
    local t = t_lo + (t_hi - t_lo) * k / flank_points
    add(polar(base_r * math.sqrt(1 + t * t), c + (half_base - involute_angle(t))))
  end
  if root_r < base_r then add(polar(root_r, c + half_base)) end
end

local gear = polygon{points = outline}
if bore > 0 then gear = gear - circle{d = bore, fn = 32} end
return gear:linear_extrude{height = thickness}
